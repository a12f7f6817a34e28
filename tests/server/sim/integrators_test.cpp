// Integrator order, determinism, no allocation, actuator limits.

#include <doctest/doctest.h>

#include <cmath>

#include "lastmile/core/units.hpp"
#include "lastmile/sim/integrators.hpp"
#include "manoeuvres.hpp"
#include "support/allocation_count.hpp"

namespace lastmile::sim::testing {

namespace {

// a smooth right-hand side: symmetric flow straightening, exponential wake, rudder already at
// its order (the actuators do not move), so the integrators show their formal order
ShipParams smooth_kvlcc2() {
  ShipParams ship = load_ship("kvlcc2_model.json");
  ship.rudder.gamma_R_minus = ship.rudder.gamma_R_plus;
  ship.propeller.wake_model = WakeModel::exponential;
  return ship;
}

ShipState run_turn(const ShipParams& ship, double dt_s, double duration_s, Integrator integrator) {
  const EnvSample env = calm_water(ship);
  ShipState state = approach_state(ship, 1.179, env);
  state.delta_rad = core::deg_to_rad(20.0);
  ShipControls controls;
  controls.rps_order = state.n_rps;
  controls.rudder_order_rad = state.delta_rad;
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) step(ship, state, controls, env, dt_s, integrator);
  return state;
}

double position_error_m(const ShipState& a, const ShipState& b) {
  return std::hypot(a.north_m - b.north_m, a.east_m - b.east_m);
}

// error ratio e(dt) / e(dt/2) against a fine reference
double error_ratio(Integrator integrator, double dt_s, double reference_dt_s) {
  const ShipParams ship = smooth_kvlcc2();
  constexpr double kDuration_s = 40.0;
  const ShipState reference = run_turn(ship, reference_dt_s, kDuration_s, Integrator::rk4);
  const double coarse = position_error_m(run_turn(ship, dt_s, kDuration_s, integrator), reference);
  const double fine =
      position_error_m(run_turn(ship, 0.5 * dt_s, kDuration_s, integrator), reference);
  MESSAGE("error at dt " << dt_s << " s: " << coarse << " m, at dt/2: " << fine << " m");
  return coarse / fine;
}

}  // namespace

TEST_CASE("halving the step cuts the RK4 error about sixteenfold") {
  const double ratio = error_ratio(Integrator::rk4, 0.4, 0.01);
  CHECK(ratio > 13.0);
  CHECK(ratio < 19.0);
}

TEST_CASE("halving the step cuts the Heun error about fourfold") {
  const double ratio = error_ratio(Integrator::heun, 0.1, 0.01);
  CHECK(ratio > 3.5);
  CHECK(ratio < 4.5);
}

TEST_CASE("halving the step halves the Euler error") {
  const double ratio = error_ratio(Integrator::euler, 0.02, 0.01);
  CHECK(ratio > 1.8);
  CHECK(ratio < 2.2);
}

TEST_CASE("a step does not allocate") {
  const ShipParams ship = load_ship("kcs.json");
  EnvSample env = calm_water(ship);
  env.wind_speed_mps = 10.0;
  env.current_speed_mps = 0.5;
  env.depth_m = 20.0;
  ShipState state = approach_state(ship, 5.0, env);
  ShipControls controls;
  controls.rudder_order_rad = 0.3;
  controls.rps_order = 1.0;
  controls.bow_thruster_order = 0.5;
  controls.anchor_down = true;
  controls.point_force_count = 1;
  controls.point_forces[0] = {50.0, 10.0, 0.0, 1e5};
  const long before = lastmile::testing::allocations_so_far();
  REQUIRE(before > 0);  // the counter sees the set-up's allocations, so it counts at all
  for (int i = 0; i < 100; ++i) {
    step(ship, state, controls, env, 0.05, Integrator::rk4);
    step(ship, state, controls, env, 0.05, Integrator::heun);
    step(ship, state, controls, env, 0.05, Integrator::euler);
  }
  CHECK(lastmile::testing::allocations_so_far() - before == 0);
  CHECK(std::isfinite(state.north_m));
}

TEST_CASE("the same inputs give bit-identical trajectories") {
  const ShipParams ship = load_ship("kcs.json");
  const ShipState a = run_turn(ship, 0.1, 200.0, Integrator::rk4);
  const ShipState b = run_turn(ship, 0.1, 200.0, Integrator::rk4);
  CHECK(a.north_m == b.north_m);
  CHECK(a.east_m == b.east_m);
  CHECK(a.psi_rad == b.psi_rad);
  CHECK(a.u_mps == b.u_mps);
}

TEST_CASE("heading stays in 0 to 2 pi through a full turn") {
  const ShipParams ship = load_ship("kvlcc2_model.json");
  const EnvSample env = calm_water(ship);
  ShipState state = approach_state(ship, 1.179, env);
  ShipControls controls;
  controls.rps_order = state.n_rps;
  controls.rudder_order_rad = core::deg_to_rad(-35.0);
  for (int i = 0; i < 20000; ++i) {
    step(ship, state, controls, env, 0.01, Integrator::rk4);
    REQUIRE(state.psi_rad >= 0.0);
    REQUIRE(state.psi_rad < core::kTwoPi);
  }
}

TEST_CASE("the rudder moves at its rate limit and stops at hard over") {
  const ShipParams ship = load_ship("kcs.json");
  ShipState state;
  ShipControls controls;
  controls.rudder_order_rad = core::deg_to_rad(60.0);
  advance_actuators(ship, state, controls, 1.0);
  CHECK(state.delta_rad == doctest::Approx(core::deg_to_rad(2.32)));
  for (int i = 0; i < 100; ++i) advance_actuators(ship, state, controls, 1.0);
  CHECK(state.delta_rad == doctest::Approx(core::deg_to_rad(35.0)));
}

TEST_CASE("the shaft follows its order with a first-order lag within its limits") {
  const ShipParams ship = load_ship("kcs.json");
  ShipState state;
  ShipControls controls;
  controls.rps_order = 10.0;
  const double tau = ship.propeller.shaft_time_constant_s;
  advance_actuators(ship, state, controls, tau);
  CHECK(state.n_rps == doctest::Approx(ship.propeller.max_rps * (1.0 - std::exp(-1.0))));
  controls.rps_order = -10.0;
  for (int i = 0; i < 100; ++i) advance_actuators(ship, state, controls, tau);
  CHECK(state.n_rps == doctest::Approx(ship.propeller.min_rps));
}

TEST_CASE("controllable pitch moves at its rate and fixed pitch stays at design") {
  ShipParams ship = load_ship("kcs.json");
  ShipState state;
  ShipControls controls;
  controls.pitch_ratio_order = -0.5;
  advance_actuators(ship, state, controls, 1.0);
  CHECK(state.pitch_ratio == ship.propeller.design_pitch_ratio);
  ship.propeller.pitch_kind = PitchKind::controllable;
  ship.propeller.min_pitch_ratio = -0.8;
  ship.propeller.pitch_rate_per_s = 0.1;
  advance_actuators(ship, state, controls, 2.0);
  CHECK(state.pitch_ratio == doctest::Approx(ship.propeller.design_pitch_ratio - 0.2));
  for (int i = 0; i < 100; ++i) advance_actuators(ship, state, controls, 1.0);
  CHECK(state.pitch_ratio == doctest::Approx(-0.5));
}

}  // namespace lastmile::sim::testing
