// step_pair() and step_four(): two or four ships in the lanes of a vector register give the same
// bits as step() of each; and step()'s AVX2 code gives the bits of its x86-64 baseline code.

#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "lastmile/core/units.hpp"
#include "lastmile/sim/integrators.hpp"
#include "lastmile/sim/seakeeping.hpp"
#include "lastmile/sim/waves.hpp"
#include "manoeuvres.hpp"
#include "model_detail.hpp"

namespace lastmile::sim::testing {

namespace {

// the five ships of scenarios/ships
constexpr const char* kShipFiles[] = {"kcs.json", "kvlcc2.json", "kvlcc2_model.json", "tug.json",
                                      "pilot_boat.json"};

// the approach speed the tests give a ship: the MMG standard paper's model test speed for the
// KVLCC2 model, 5 m/s for the full-scale ships
double test_speed_mps(const std::string& ship_file) {
  return ship_file == "kvlcc2_model.json" ? 1.179 : 5.0;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// the first field of `a` whose bits differ from `b`'s, or "" where none does
std::string first_difference(const ShipState& a, const ShipState& b) {
  const std::pair<const char*, double ShipState::*> fields[] = {
      {"north_m", &ShipState::north_m},
      {"east_m", &ShipState::east_m},
      {"psi_rad", &ShipState::psi_rad},
      {"u_mps", &ShipState::u_mps},
      {"v_mps", &ShipState::v_mps},
      {"r_radps", &ShipState::r_radps},
      {"delta_rad", &ShipState::delta_rad},
      {"n_rps", &ShipState::n_rps},
      {"pitch_ratio", &ShipState::pitch_ratio},
      {"bow_thrust_ratio", &ShipState::bow_thrust_ratio},
      {"stern_thrust_ratio", &ShipState::stern_thrust_ratio},
      {"anchor_north_m", &ShipState::anchor_north_m},
      {"anchor_east_m", &ShipState::anchor_east_m}};
  for (const auto& [name, field] : fields) {
    if (!same_bits(a.*field, b.*field)) return name;
  }
  const std::pair<const char*, double SeakeepingState::*> motions[] = {
      {"z_m", &SeakeepingState::z_m},         {"w_mps", &SeakeepingState::w_mps},
      {"phi_rad", &SeakeepingState::phi_rad}, {"p_radps", &SeakeepingState::p_radps},
      {"theta_rad", &SeakeepingState::theta_rad}, {"q_radps", &SeakeepingState::q_radps}};
  for (const auto& [name, field] : motions) {
    if (!same_bits(a.seakeeping.*field, b.seakeeping.*field)) return name;
  }
  if (a.anchor_deployed != b.anchor_deployed) return "anchor_deployed";
  return "";
}

// one ship of a pair: its state, orders and surroundings
struct Lane {
  ShipState state;
  ShipControls controls;
  EnvSample env;
};

// runs `steps` steps of a and b by step_pair() and, beside it, of copies by two step()s,
// comparing all bits after every step; returns how many steps the lanes took (or -1 at the
// first difference, which it reports)
int run_pair(const ShipParams& ship, Lane a, Lane b, int steps, double dt_s,
             void (*change)(int, Lane&, Lane&) = nullptr) {
  Lane alone_a = a;
  Lane alone_b = b;
  int lanes = 0;
  for (int i = 0; i < steps; ++i) {
    if (change != nullptr) {
      change(i, a, b);
      change(i, alone_a, alone_b);
    }
    if (step_pair(ship, a.state, a.controls, a.env, b.state, b.controls, b.env, dt_s)) ++lanes;
    step(ship, alone_a.state, alone_a.controls, alone_a.env, dt_s, Integrator::rk4);
    step(ship, alone_b.state, alone_b.controls, alone_b.env, dt_s, Integrator::rk4);
    const std::string diff_a = first_difference(a.state, alone_a.state);
    const std::string diff_b = first_difference(b.state, alone_b.state);
    if (!diff_a.empty() || !diff_b.empty()) {
      FAIL_CHECK("step " << i << ": ship a differs in '" << diff_a << "', ship b in '" << diff_b
                         << "'");
      return -1;
    }
    a.env.time_s += dt_s;
    b.env.time_s += dt_s;
    alone_a.env.time_s += dt_s;
    alone_b.env.time_s += dt_s;
  }
  return lanes;
}

// runs `steps` steps of four ships by step_four() and, beside it, of copies by four step()s,
// comparing all bits after every step; returns how many ship-steps the lanes took (or -1 at the
// first difference, which it reports). `change` may change a ship's orders or surroundings
// (the ship's index, the step's) before a step.
// `stepper`: step_four(), or the four lanes alone (four_lanes_only()).
using FourStepper = int (*)(const ShipParams&, const std::array<ShipStep, 4>&, double);
using FourChange = std::function<void(int, int, Lane&)>;
int run_four(const ShipParams& ship, std::array<Lane, 4> four, int steps, double dt_s,
             const FourChange& change = nullptr, FourStepper stepper = step_four) {
  std::array<Lane, 4> alone = four;
  int lanes = 0;
  for (int i = 0; i < steps; ++i) {
    for (int s = 0; s < 4; ++s) {
      if (change == nullptr) continue;
      change(s, i, four[static_cast<std::size_t>(s)]);
      change(s, i, alone[static_cast<std::size_t>(s)]);
    }
    lanes += stepper(ship,
                       {ShipStep{four[0].state, four[0].controls, four[0].env},
                        ShipStep{four[1].state, four[1].controls, four[1].env},
                        ShipStep{four[2].state, four[2].controls, four[2].env},
                        ShipStep{four[3].state, four[3].controls, four[3].env}},
                       dt_s);
    for (std::size_t s = 0; s < 4; ++s) {
      step(ship, alone[s].state, alone[s].controls, alone[s].env, dt_s, Integrator::rk4);
      const std::string diff = first_difference(four[s].state, alone[s].state);
      if (!diff.empty()) {
        FAIL_CHECK("step " << i << ": ship " << s << " differs in '" << diff << "'");
        return -1;
      }
      four[s].env.time_s += dt_s;
      alone[s].env.time_s += dt_s;
    }
  }
  return lanes;
}

// detail::step_in_four_lanes(), and step() of each ship where the lanes did not step them: 4 or 0
int four_lanes_only(const ShipParams& ship, const std::array<ShipStep, 4>& four, double dt_s) {
  if (detail::step_in_four_lanes(ship, four, dt_s)) return 4;
  for (const ShipStep& s : four) step(ship, s.state, s.controls, s.env, dt_s, Integrator::rk4);
  return 0;
}

// a ship at `speed_mps` with its self-propulsion shaft, putting the rudder over to rudder_deg
Lane turning(const ShipParams& ship, double speed_mps, double rudder_deg, const EnvSample& env) {
  Lane lane;
  lane.env = env;
  lane.state = approach_state(ship, speed_mps, env);
  lane.controls.rps_order = lane.state.n_rps;
  lane.controls.pitch_ratio_order = lane.state.pitch_ratio;
  lane.controls.rudder_order_rad = core::deg_to_rad(rudder_deg);
  return lane;
}

EnvSample windy_shallow(const ShipParams& ship, double wind_kn, double wind_from_deg,
                        double depth_over_draught) {
  EnvSample env = calm_water(ship);
  env.wind_speed_mps = core::kn_to_mps(wind_kn);
  env.wind_from_rad = core::deg_to_rad(wind_from_deg);
  env.current_speed_mps = core::kn_to_mps(1.2);
  env.current_set_rad = core::deg_to_rad(200.0);
  env.depth_m = depth_over_draught * ship.draft_m;
  return env;
}

}  // namespace

TEST_CASE("step_pair gives the bits of two step calls, in the lanes, for every ship") {
  for (const std::string ship_file : kShipFiles) {
    CAPTURE(ship_file);
    const ShipParams ship = load_ship(ship_file);
    const double speed_mps = test_speed_mps(ship_file);
    SUBCASE("calm deep water, rudders to either side") {
      const Lane a = turning(ship, speed_mps, 20.0, calm_water(ship));
      const Lane b = turning(ship, 0.8 * speed_mps, -10.0, calm_water(ship));
      const int lanes = run_pair(ship, a, b, 1500, 0.05);
      CHECK(lanes > 1400);
    }
    SUBCASE("wind, current and shallow water, different for each ship") {
      const Lane a = turning(ship, speed_mps, 35.0, windy_shallow(ship, 25.0, 60.0, 1.5));
      const Lane b = turning(ship, speed_mps, -35.0, windy_shallow(ship, 10.0, 300.0, 3.0));
      const int lanes = run_pair(ship, a, b, 1500, 0.05);
      CHECK(lanes > 1400);
    }
    SUBCASE("one ship in calm air, the other in wind") {
      const Lane a = turning(ship, speed_mps, 5.0, calm_water(ship));
      const Lane b = turning(ship, speed_mps, 5.0, windy_shallow(ship, 30.0, 90.0, 1.2));
      const int lanes = run_pair(ship, a, b, 1000, 0.1);
      CHECK(lanes > 900);
    }
  }
}

TEST_CASE("step_pair steps heave, pitch and roll in waves beside the lanes, with the same bits") {
  const ShipParams ship = load_ship("kcs.json");
  const Lane a = turning(ship, 6.0, 20.0, windy_shallow(ship, 20.0, 45.0, 2.0));
  Lane b = turning(ship, 7.0, -15.0, calm_water(ship));
  SUBCASE("a regular wave on one ship") {
    const SeakeepingExcitation excitation = seakeeping_excitation(
        ship.seakeeping, regular_wave(1.0, 9.0, 0.5, 0.0), b.state.u_mps, 0.3);
    b.env.wave_excitation = &excitation;
    CHECK(run_pair(ship, a, b, 600, 0.1) == 600);
  }
  SUBCASE("an irregular sea on both, and the motion decaying after it") {
    const WaveField sea = irregular_sea(2.5, 9.0, 1.0, SpectrumShape{}, 24, 7);
    const SeakeepingExcitation excitation_a = seakeeping_excitation(ship.seakeeping, sea, 6.0, 0.0);
    const SeakeepingExcitation excitation_b = seakeeping_excitation(ship.seakeeping, sea, 7.0, 0.5);
    Lane a_waves = a;
    a_waves.env.wave_excitation = &excitation_a;
    b.env.wave_excitation = &excitation_b;
    const int lanes = run_pair(ship, a_waves, b, 600, 0.1, [](int i, Lane& x, Lane& y) {
      if (i == 300) x.env.wave_excitation = nullptr;
      if (i == 400) y.env.wave_excitation = nullptr;
    });
    CHECK(lanes == 600);
  }
}

TEST_CASE("step_pair of one ship with itself steps it twice") {
  const ShipParams ship = load_ship("kcs.json");
  const Lane lane = turning(ship, 6.0, 20.0, calm_water(ship));
  ShipState twice = lane.state;
  ShipState alone = lane.state;
  CHECK_FALSE(step_pair(ship, twice, lane.controls, lane.env, twice, lane.controls, lane.env, 0.1));
  step(ship, alone, lane.controls, lane.env, 0.1, Integrator::rk4);
  step(ship, alone, lane.controls, lane.env, 0.1, Integrator::rk4);
  CHECK(first_difference(twice, alone).empty());
}

TEST_CASE("step_pair keeps in the lanes a turn so tight that r L exceeds the speed") {
  const ShipParams ship = load_ship("kcs.json");
  const Lane a = turning(ship, 6.0, 20.0, calm_water(ship));
  Lane slow = turning(ship, 0.3, 35.0, calm_water(ship));
  slow.state.r_radps = 0.01;  // r L = 2.3 m/s, and a drift angle beyond the arcsine's polynomial
  CHECK(run_pair(ship, a, slow, 100, 0.1) == 100);
}

TEST_CASE("step_pair gives the exponential wake model the bits of step") {
  ShipParams ship = load_ship("kvlcc2_model.json");
  ship.propeller.wake_model = WakeModel::exponential;
  const Lane a = turning(ship, 1.179, 35.0, calm_water(ship));
  const Lane b = turning(ship, 1.0, -20.0, calm_water(ship));
  CHECK(run_pair(ship, a, b, 3000, 0.01) > 2900);
}

TEST_CASE("step_pair leaves to step what the lanes do not carry, with the same bits") {
  const ShipParams ship = load_ship("kcs.json");
  const Lane turning_a = turning(ship, 6.0, 20.0, calm_water(ship));
  SUBCASE("a ship at rest") {
    Lane rest = turning(ship, 0.0, 0.0, calm_water(ship));
    rest.state = ShipState{};
    rest.state.pitch_ratio = ship.propeller.design_pitch_ratio;
    rest.controls = ShipControls{};
    CHECK(run_pair(ship, turning_a, rest, 200, 0.1) == 0);
  }
  SUBCASE("a crash stop: the lanes until the shaft reverses, then step") {
    Lane stopping = turning(ship, 6.0, 0.0, calm_water(ship));
    stopping.controls.rps_order = -stopping.state.n_rps;
    const int lanes = run_pair(ship, turning_a, stopping, 3000, 0.1);
    CHECK(lanes > 0);
    CHECK(lanes < 3000);
  }
  SUBCASE("a tug's push") {
    Lane pushed = turning(ship, 4.0, 0.0, calm_water(ship));
    pushed.controls.point_force_count = 1;
    pushed.controls.point_forces[0] = {-80.0, 16.0, 0.0, -2e5};
    CHECK(run_pair(ship, turning_a, pushed, 300, 0.1) == 0);
  }
  SUBCASE("the anchor let go halfway") {
    const Lane anchoring = turning(ship, 2.0, 0.0, windy_shallow(ship, 20.0, 90.0, 2.0));
    const int lanes = run_pair(ship, turning_a, anchoring, 400, 0.1, [](int i, Lane& a, Lane&) {
      a.controls.anchor_down = i >= 200;
    });
    CHECK(lanes == 200);
  }
  SUBCASE("the bow thruster") {
    const ShipParams tug = load_ship("tug.json");
    Lane a = turning(tug, 3.0, 10.0, calm_water(tug));
    const Lane b = turning(tug, 3.0, -10.0, calm_water(tug));
    a.controls.bow_thruster_order = 1.0;
    const int lanes = run_pair(tug, a, b, 300, 0.1);
    CHECK(lanes == (tug.bow_thruster.present ? 0 : 300));
  }
}

TEST_CASE("ships in gusts, a changing current and changing depths step as if their surroundings were computed afresh") {
  // step() and step_pair() keep the state-independent part of a ship's surroundings between
  // steps (per thread). The same steps, each on a new thread (nothing kept), are the reference.
  const ShipParams ship = load_ship("kcs.json");
  Lane a = turning(ship, 5.0, 20.0, windy_shallow(ship, 20.0, 60.0, 1.5));
  Lane b = turning(ship, 5.0, -15.0, windy_shallow(ship, 12.0, 300.0, 3.0));
  Lane paired_a = a;
  Lane paired_b = b;
  Lane fresh_a = a;
  Lane fresh_b = b;
  const auto vary = [&ship](int i, Lane& first, Lane& second) {
    // gusts, with lulls to calm air; a current that drops out and veers; a second ship that
    // moves between three depths
    first.env.wind_speed_mps = i % 50 < 5 ? 0.0 : 10.0 + 3.0 * std::sin(0.37 * i);
    first.env.current_speed_mps = i % 30 < 3 ? 0.0 : 0.5 + 0.2 * std::cos(0.11 * i);
    first.env.current_set_rad = 3.0 + 0.01 * (i % 7);
    second.env.wind_speed_mps = 12.0 + 2.0 * std::cos(0.23 * i);
    second.env.depth_m = ship.draft_m * (1.3 + 0.2 * ((i / 40) % 3));
  };
  const double dt_s = 0.1;
  int lanes = 0;
  for (int i = 0; i < 600; ++i) {
    CAPTURE(i);
    vary(i, a, b);
    vary(i, paired_a, paired_b);
    vary(i, fresh_a, fresh_b);
    step(ship, a.state, a.controls, a.env, dt_s, Integrator::rk4);
    step(ship, b.state, b.controls, b.env, dt_s, Integrator::rk4);
    if (step_pair(ship, paired_a.state, paired_a.controls, paired_a.env, paired_b.state,
                  paired_b.controls, paired_b.env, dt_s)) {
      ++lanes;
    }
    for (Lane* fresh : {&fresh_a, &fresh_b}) {
      std::thread([&ship, fresh, dt_s] {
        step(ship, fresh->state, fresh->controls, fresh->env, dt_s, Integrator::rk4);
      }).join();
    }
    REQUIRE(first_difference(a.state, fresh_a.state) == "");
    REQUIRE(first_difference(b.state, fresh_b.state) == "");
    REQUIRE(first_difference(paired_a.state, fresh_a.state) == "");
    REQUIRE(first_difference(paired_b.state, fresh_b.state) == "");
    for (Lane* lane : {&a, &b, &paired_a, &paired_b, &fresh_a, &fresh_b}) lane->env.time_s += dt_s;
  }
  // calm air on one ship sends the pair to step() (see lanes.hpp); the rest runs in the lanes
  CHECK(lanes > 500);
}

TEST_CASE("step_four gives the bits of four step calls, in four lanes, for every ship") {
  // four lanes where the processor has AVX2, else two pairs: the same bits either way
  const bool four_lanes = detail::four_lanes_available();
  MESSAGE("step_four() runs " << std::string(four_lanes ? "four lanes" : "two pairs") << " here");
  const WaveField sea = irregular_sea(2.5, 9.0, 1.0, SpectrumShape{}, 24, 7);
  for (const std::string ship_file : kShipFiles) {
    CAPTURE(ship_file);
    const ShipParams ship = load_ship(ship_file);
    const double speed_mps = test_speed_mps(ship_file);
    const SeakeepingExcitation regular = seakeeping_excitation(
        ship.seakeeping, regular_wave(1.0, 9.0, 0.5, 0.0), speed_mps, 0.3);
    const SeakeepingExcitation irregular_a =
        seakeeping_excitation(ship.seakeeping, sea, speed_mps, 0.0);
    const SeakeepingExcitation irregular_b =
        seakeeping_excitation(ship.seakeeping, sea, 0.8 * speed_mps, 0.5);
    // four ships in four surroundings: calm deep water; wind, current and shallow water in a
    // regular wave; two in an irregular sea, one of them in calm air
    std::array<Lane, 4> four = {
        turning(ship, speed_mps, 20.0, calm_water(ship)),
        turning(ship, speed_mps, -35.0, windy_shallow(ship, 25.0, 60.0, 1.5)),
        turning(ship, 0.8 * speed_mps, 10.0, windy_shallow(ship, 10.0, 300.0, 3.0)),
        turning(ship, speed_mps, -5.0, calm_water(ship))};
    four[1].env.wave_excitation = &regular;
    four[2].env.wave_excitation = &irregular_a;
    four[3].env.wave_excitation = &irregular_b;
    // in the lanes at every step, by step_four() and by the four lanes alone (which have
    // nothing to run where the processor has no AVX2)
    CHECK(run_four(ship, four, 1000, 0.05) == 4 * 1000);
    CHECK(run_four(ship, four, 1000, 0.05, nullptr, four_lanes_only) == (four_lanes ? 4000 : 0));
  }
}

TEST_CASE("step_four steps heave, pitch and roll in four lanes where all four are in the same sea") {
  const ShipParams ship = load_ship("kcs.json");
  const WaveField sea = irregular_sea(2.5, 9.0, 1.0, SpectrumShape{}, 24, 7);
  const WaveField swell = regular_wave(1.5, 12.0, 2.0, 0.0);
  std::array<SeakeepingExcitation, 4> in_sea;
  std::array<SeakeepingExcitation, 4> in_swell;
  std::array<Lane, 4> four;
  for (std::size_t s = 0; s < 4; ++s) {
    const double speed_mps = 5.0 + 0.5 * static_cast<double>(s);
    const double heading_rad = 0.4 * static_cast<double>(s);
    in_sea[s] = seakeeping_excitation(ship.seakeeping, sea, speed_mps, heading_rad);
    in_swell[s] = seakeeping_excitation(ship.seakeeping, swell, speed_mps, heading_rad);
    four[s] = turning(ship, speed_mps, s % 2 == 0 ? 20.0 : -15.0,
                      windy_shallow(ship, 10.0 + 5.0 * static_cast<double>(s), 45.0, 2.0));
  }
  // the same sea on all four, then a swell on two of them (terms of another number: each ship
  // alone), then the swell on all four, then calm water with the motion decaying
  const int lanes = run_four(ship, four, 800, 0.05, [&](int s, int i, Lane& lane) {
    const auto at = static_cast<std::size_t>(s);
    if (i < 200) {
      lane.env.wave_excitation = &in_sea[at];
    } else if (i < 400) {
      lane.env.wave_excitation = s < 2 ? &in_swell[at] : &in_sea[at];
    } else if (i < 600) {
      lane.env.wave_excitation = &in_swell[at];
    } else {
      lane.env.wave_excitation = nullptr;
    }
  });
  CHECK(lanes == 4 * 800);
}

TEST_CASE("step_four leaves to step_pair and step what the four lanes do not carry, with the same bits") {
  const ShipParams ship = load_ship("kcs.json");
  const EnvSample windy = windy_shallow(ship, 20.0, 90.0, 2.0);
  const std::array<Lane, 4> four = {
      turning(ship, 6.0, 20.0, windy), turning(ship, 5.0, -20.0, windy),
      turning(ship, 4.0, 10.0, windy), turning(ship, 6.0, 0.0, windy)};
  SUBCASE("a tug's push on one ship: its pair by step(), the other pair in its lanes") {
    const auto push = [](int s, int i, Lane& lane) {
      lane.controls.point_force_count = s == 2 && i >= 100 ? 1 : 0;
      lane.controls.point_forces[0] = {-80.0, 16.0, 0.0, -2e5};
    };
    CHECK(run_four(ship, four, 300, 0.1, push) == 4 * 100 + 2 * 200);
    if (detail::four_lanes_available()) {
      CHECK(run_four(ship, four, 300, 0.1, push, four_lanes_only) == 4 * 100);
    }
  }
  SUBCASE("a crash stop: the lanes until the shaft reverses") {
    const auto stop = [](int s, int i, Lane& lane) {
      if (s == 3 && i == 0) lane.controls.rps_order = -lane.controls.rps_order;
    };
    const int lanes = run_four(ship, four, 3000, 0.1, stop);
    CHECK(lanes > 2 * 3000);
    CHECK(lanes < 4 * 3000);
    if (detail::four_lanes_available()) {
      const int alone = run_four(ship, four, 3000, 0.1, stop, four_lanes_only);
      CHECK(alone > 0);
      CHECK(alone < 4 * 3000);
    }
  }
  SUBCASE("one ship twice: step()s in order") {
    std::array<Lane, 4> same = four;
    std::array<Lane, 4> alone = four;
    CHECK(step_four(ship,
                    {ShipStep{same[0].state, same[0].controls, same[0].env},
                     ShipStep{same[1].state, same[1].controls, same[1].env},
                     ShipStep{same[0].state, same[0].controls, same[0].env},
                     ShipStep{same[3].state, same[3].controls, same[3].env}},
                    0.1) == 0);
    for (const std::size_t s : {0, 1, 0, 3}) {
      step(ship, alone[s].state, alone[s].controls, alone[s].env, 0.1, Integrator::rk4);
    }
    for (const std::size_t s : {0, 1, 3}) {
      CHECK(first_difference(same[s].state, alone[s].state).empty());
    }
  }
}

TEST_CASE("step runs its AVX2 code with the bits of the x86-64 baseline code, in every case") {
  // step() is compiled for AVX2 and for the baseline, and the processor's code is picked as the
  // program loads; detail::step_baseline() is the baseline code on any processor. Where the
  // processor has no AVX2 both are the baseline, and this holds trivially.
  const std::string code = __builtin_cpu_supports("avx2") ? "AVX2" : "baseline";
  MESSAGE("step() runs the " << code << " code on this processor");
  // runs `steps` steps of `lane` by step() and by step_baseline(), comparing all bits after
  // every step; `change` may change the orders or surroundings before a step. Returns the
  // number of steps that ended in the same bits, up to the first that did not.
  const auto run_both = [](const ShipParams& ship, const Lane& lane, int steps, double dt_s,
                           Integrator integrator, void (*change)(int, Lane&)) {
    Lane picked = lane;
    Lane baseline = lane;
    for (int i = 0; i < steps; ++i) {
      if (change != nullptr) {
        change(i, picked);
        change(i, baseline);
      }
      step(ship, picked.state, picked.controls, picked.env, dt_s, integrator);
      detail::step_baseline(ship, baseline.state, baseline.controls, baseline.env, dt_s,
                            integrator);
      const std::string diff = first_difference(picked.state, baseline.state);
      if (!diff.empty()) {
        FAIL_CHECK("step " << i << " differs in '" << diff << "'");
        return i;
      }
      picked.env.time_s += dt_s;
      baseline.env.time_s += dt_s;
    }
    return steps;
  };
  const WaveField sea = irregular_sea(2.5, 9.0, 1.0, SpectrumShape{}, 24, 7);
  for (const std::string ship_file : kShipFiles) {
    CAPTURE(ship_file);
    const ShipParams ship = load_ship(ship_file);
    const double speed_mps = test_speed_mps(ship_file);
    const SeakeepingExcitation excitation =
        seakeeping_excitation(ship.seakeeping, sea, speed_mps, 0.0);
    for (const Integrator integrator : {Integrator::rk4, Integrator::heun, Integrator::euler}) {
      CAPTURE(static_cast<int>(integrator));
      // a zigzag of the rudder in wind, current and shallow water, in an irregular sea
      Lane zigzag = turning(ship, speed_mps, 20.0, windy_shallow(ship, 25.0, 60.0, 1.5));
      zigzag.env.wave_excitation = &excitation;
      CHECK(run_both(ship, zigzag, 800, 0.05, integrator, [](int i, Lane& lane) {
              if (i % 200 == 100) lane.controls.rudder_order_rad = -lane.controls.rudder_order_rad;
            }) == 800);
      // a crash stop, the anchor let go, a tug's push and the thrusters, in calm deep water
      Lane manoeuvres = turning(ship, speed_mps, 0.0, calm_water(ship));
      CHECK(run_both(ship, manoeuvres, 1200, 0.05, integrator, [](int i, Lane& lane) {
              if (i == 0) lane.controls.rps_order = -lane.controls.rps_order;
              lane.controls.anchor_down = i >= 400 && i < 700;
              lane.controls.point_force_count = i >= 700 && i < 900 ? 1 : 0;
              lane.controls.point_forces[0] = {-20.0, 4.0, 0.0, -5e4};
              lane.controls.bow_thruster_order = i >= 900 ? 1.0 : 0.0;
              lane.controls.stern_thruster_order = i >= 1000 ? -1.0 : 0.0;
            }) == 1200);
    }
  }
}

}  // namespace lastmile::sim::testing
