// lastmile-bench-sim: throughput of the own-ship model and the wall time of a model-scale
// turning trial, printed beside the targets of issue #2. A benchmark, never a test assertion.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "lastmile/core/units.hpp"
#include "lastmile/shipfile/ship_file.hpp"
#include "lastmile/sim/integrators.hpp"
#include "lastmile/sim/propulsion.hpp"
#include "lastmile/tools/trial_runner.hpp"
#include "lastmile/tools/wave_forcing.hpp"
#include "bench_gusts.hpp"
// the model's force kernels, for the trial's floor (trial_floor_ms()): internal to lastmile_sim
#include "model_detail.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using lastmile::core::deg_to_rad;
namespace sim = lastmile::sim;
namespace tools = lastmile::tools;
using tools::bench::gust_table;
using tools::bench::GustTable;
using tools::bench::wind_at;

constexpr double kTargetStepsPerSecond = 5.0e6;
constexpr double kTargetTrial_ms = 4.0;
constexpr long kThroughputSteps = 500000;
constexpr int kTrialRepetitions = 3;  // per placement
/// Stack depths the measurements run at (see over_placements()).
constexpr int kPlacements = 16;
constexpr std::size_t kPlacementStep_B = 256;
/// The MMG standard paper's KVLCC2 model test speed [m/s] (Yasukawa & Yoshimura 2015, 1.179).
constexpr double kKvlcc2ModelSpeed_mps = 1.179;
/// The timed trial: its rudder [deg], step [s] and length [s] (the floor runs the same steps).
constexpr double kTrialRudder_deg = 35.0;
constexpr double kTrialDt_s = 0.01;
constexpr double kTrialDuration_s = 250.0;
constexpr long kTrialSteps = static_cast<long>(kTrialDuration_s / kTrialDt_s + 0.5);

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// run() with the stack `bytes` deeper (run must not be inlined here, so that its frame, and
/// the states it keeps there, move down).
template <class Run>
[[gnu::noinline]] double at_depth(std::size_t bytes, const Run& run) {
  volatile char* pad = static_cast<volatile char*>(__builtin_alloca(bytes + 1));
  pad[0] = 0;
  pad[bytes] = 0;
  return run();
}

/// The best and the worst of a measurement's figures.
struct Spread {
  double best = 0.0;
  double worst = 0.0;
};

/// run() (a rate: larger is better) at kPlacements stack depths kPlacementStep_B apart, over
/// 4 KB: the step's speed depends by up to a third on where the states lie relative to the
/// ship's other data (loads that share the low 12 address bits with a pending store wait for
/// it), and the binary's path and environment move the stack. Best and worst placement.
template <class Run>
Spread over_placements(const Run& run) {
  Spread spread{0.0, std::numeric_limits<double>::infinity()};
  for (int p = 0; p < kPlacements; ++p) {
    const double rate = at_depth(static_cast<std::size_t>(p) * kPlacementStep_B, run);
    spread.best = std::max(spread.best, rate);
    spread.worst = std::min(spread.worst, rate);
  }
  return spread;
}

/// Vessel-steps per second of step() (and the sea motion in waves), best and worst placement;
/// `gusts`: the wind's speed new at every step.
Spread steps_per_second(const sim::ShipParams& ship, const sim::EnvSample& env,
                        const sim::WaveField& waves, double speed_mps, bool gusts,
                        double& sink) {
  const GustTable wind_mps = gust_table(env.wind_speed_mps, gusts);
  return over_placements([&]() __attribute__((noinline)) {
    sim::ShipState state;
    state.u_mps = speed_mps;
    state.n_rps = sim::self_propulsion_rps(ship, speed_mps, env);
    state.pitch_ratio = ship.propeller.design_pitch_ratio;
    sim::ShipControls controls;
    controls.rps_order = state.n_rps;
    controls.pitch_ratio_order = ship.propeller.design_pitch_ratio;
    controls.rudder_order_rad = deg_to_rad(20.0);
    tools::WaveForcing forcing(ship, waves);
    sim::EnvSample stage_env = env;
    const double dt_s = 0.05;
    const Clock::time_point start = Clock::now();
    for (long k = 0; k < kThroughputSteps; ++k) {
      stage_env.wind_speed_mps = wind_at(wind_mps, k);
      forcing.prepare(stage_env, state, static_cast<double>(k) * dt_s);
      sim::step(ship, state, controls, stage_env, dt_s, sim::Integrator::rk4);
    }
    const double rate = static_cast<double>(kThroughputSteps) / seconds_since(start);
    sink += state.north_m + state.seakeeping.z_m;
    return rate;
  });
}

/// Vessel-steps per second of step_pair() (`ships` 2) or step_four() (`ships` 4): ships of the
/// same parameters side by side, with the rudder 20 deg to either side by turns, best and worst
/// placement; `lanes` gets the share of the ship-steps that ran in the vector lanes.
Spread lanes_steps_per_second(const sim::ShipParams& ship, const sim::EnvSample& env,
                              const sim::WaveField& waves, double speed_mps, bool gusts,
                              std::size_t ships, double& lanes, double& sink) {
  const GustTable wind_mps = gust_table(env.wind_speed_mps, gusts);
  return over_placements([&]() __attribute__((noinline)) {
    constexpr std::size_t kMost = 4;
    sim::ShipState state[kMost];
    sim::ShipControls controls[kMost];
    tools::WaveForcing forcing[kMost] = {
        tools::WaveForcing(ship, waves), tools::WaveForcing(ship, waves),
        tools::WaveForcing(ship, waves), tools::WaveForcing(ship, waves)};
    sim::EnvSample envs[kMost];
    for (std::size_t i = 0; i < kMost; ++i) {
      state[i].u_mps = speed_mps;
      state[i].n_rps = sim::self_propulsion_rps(ship, speed_mps, env);
      state[i].pitch_ratio = ship.propeller.design_pitch_ratio;
      controls[i].rps_order = state[i].n_rps;
      controls[i].pitch_ratio_order = ship.propeller.design_pitch_ratio;
      controls[i].rudder_order_rad = deg_to_rad(i % 2 == 0 ? 20.0 : -20.0);
      envs[i] = env;
    }
    const double dt_s = 0.05;
    const long group_steps = kThroughputSteps / static_cast<long>(ships);
    long in_lanes = 0;
    const Clock::time_point start = Clock::now();
    for (long k = 0; k < group_steps; ++k) {
      for (std::size_t i = 0; i < ships; ++i) {
        envs[i].wind_speed_mps = wind_at(wind_mps, k + 17 * static_cast<long>(i));
        forcing[i].prepare(envs[i], state[i], static_cast<double>(k) * dt_s);
      }
      if (ships == 2) {
        if (sim::step_pair(ship, state[0], controls[0], envs[0], state[1], controls[1],
                           envs[1], dt_s)) {
          in_lanes += 2;
        }
      } else {
        in_lanes += sim::step_four(ship,
                                   {sim::ShipStep{state[0], controls[0], envs[0]},
                                    sim::ShipStep{state[1], controls[1], envs[1]},
                                    sim::ShipStep{state[2], controls[2], envs[2]},
                                    sim::ShipStep{state[3], controls[3], envs[3]}},
                                   dt_s);
      }
    }
    const double ship_steps = static_cast<double>(group_steps) * static_cast<double>(ships);
    const double rate = ship_steps / seconds_since(start);
    lanes = static_cast<double>(in_lanes) / ship_steps;
    for (std::size_t i = 0; i < ships; ++i) sink += state[i].north_m;
    return rate;
  });
}

/// The timed trial's wall time and where it ends.
struct TrialTiming {
  Spread ms;          ///< [ms]
  double x_m = 0.0;   ///< the last output row's x (along the approach course)
  double y_m = 0.0;   ///< and y (to starboard)
};

/// Wall time [ms] of the 250 s KVLCC2 model turning trial at dt = 0.01 s by `integrator`: the
/// best of kTrialRepetitions runs, at the best and at the worst placement.
TrialTiming trial_times_ms(const sim::ShipParams& ship, sim::Integrator integrator,
                           double& sink) {
  TrialTiming timing;
  tools::TrialConditions c;
  c.integrator = integrator;
  c.approach_speed_mps = kKvlcc2ModelSpeed_mps;
  c.approach_rps = sim::self_propulsion_rps(ship, c.approach_speed_mps, c.env);
  c.rudder_rate_radps = ship.rudder.rate_radps;
  c.dt_s = kTrialDt_s;
  c.output_dt_s = 0.1;
  c.duration_s = kTrialDuration_s;
  tools::ManoeuvreSpec turn;
  turn.rudder_rad = deg_to_rad(kTrialRudder_deg);
  // as rates (1 / ms), so that over_placements() picks the fastest
  const Spread rates = over_placements([&]() __attribute__((noinline)) {
    double best_ms = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < kTrialRepetitions; ++rep) {
      const Clock::time_point start = Clock::now();
      const tools::TrialRun run = tools::run_trial(ship, turn, c);
      best_ms = std::min(best_ms, 1e3 * seconds_since(start));
      timing.x_m = run.series.back().x_m;
      timing.y_m = run.series.back().y_m;
      sink += timing.x_m;
    }
    return 1.0 / best_ms;
  });
  timing.ms = {1.0 / rates.best, 1.0 / rates.worst};
  return timing;
}

/// Wall time [ms] of the trial's floor: its 25,000 RK4 steps of the surge, sway and yaw alone,
/// with the rudder at 35 deg throughout, by the force kernels that step() compiles into its
/// stages (stage_forces(), motion_rates()). Every stage waits for the one before (its forces
/// need the speed and drift that the last stage's accelerations give), and nothing else is
/// done: no position, heading, actuators, heave, pitch and roll, or the trial's bookkeeping.
/// So no RK4 run of the trial by these kernels can take less on this machine. The best of
/// kTrialRepetitions runs, at the best and the worst placement.
Spread trial_floor_ms(const sim::ShipParams& ship, double& sink) {
  namespace detail = sim::detail;
  const sim::EnvSample calm;
  const double u0_mps = kKvlcc2ModelSpeed_mps;
  const double n_rps = sim::self_propulsion_rps(ship, u0_mps, calm);
  const double pitch_ratio = ship.propeller.design_pitch_ratio;
  const double dt_s = kTrialDt_s;
  const long steps = kTrialSteps;
  const Spread rates = over_placements([&]() __attribute__((noinline)) {
    // (copied: the memo behind the reference holds only until the next call on this thread)
    const detail::StepEnvironment step_env = detail::step_environment(ship, calm);
    const detail::RudderAngle rudder =
        detail::rudder_angle(ship, step_env.forces, deg_to_rad(kTrialRudder_deg));
    detail::NoFallback scalar;
    // du/dt, dv/dt, dr/dt at u, v, r (the heading is left at north: no wind, no current)
    const auto accelerations = [&](double u, double v, double r) __attribute__((always_inline)) {
      const detail::BasicStageForces<double> f = detail::stage_forces(
          ship, step_env, 0.0, u, v, r, n_rps, pitch_ratio, 1.0, 0.0, rudder.trig, scalar);
      return detail::motion_rates(ship.derived, f.wrench, f.lift, rudder, u, v, r, 1.0, 0.0,
                                  0.0, 0.0);
    };
    double best_ms = std::numeric_limits<double>::infinity();
    for (int rep = 0; rep < kTrialRepetitions; ++rep) {
      double u = u0_mps;
      double v = 0.0;
      double r = 0.0;
      const Clock::time_point start = Clock::now();
      for (long k = 0; k < steps; ++k) {
        const auto k1 = accelerations(u, v, r);
        const double h2 = 0.5 * dt_s;
        const auto k2 =
            accelerations(u + h2 * k1.u_mps2, v + h2 * k1.v_mps2, r + h2 * k1.r_radps2);
        const auto k3 =
            accelerations(u + h2 * k2.u_mps2, v + h2 * k2.v_mps2, r + h2 * k2.r_radps2);
        const auto k4 =
            accelerations(u + dt_s * k3.u_mps2, v + dt_s * k3.v_mps2, r + dt_s * k3.r_radps2);
        const double w = dt_s / 6.0;
        u += w * (k1.u_mps2 + 2.0 * (k2.u_mps2 + k3.u_mps2) + k4.u_mps2);
        v += w * (k1.v_mps2 + 2.0 * (k2.v_mps2 + k3.v_mps2) + k4.v_mps2);
        r += w * (k1.r_radps2 + 2.0 * (k2.r_radps2 + k3.r_radps2) + k4.r_radps2);
      }
      best_ms = std::min(best_ms, 1e3 * seconds_since(start));
      sink += u + v + r;
    }
    return 1.0 / best_ms;
  });
  return {1.0 / rates.best, 1.0 / rates.worst};
}

/// The 1, 5 and 15 minute load averages from /proc/loadavg, or a note where they cannot be
/// read (the figures mean little on a loaded machine, so they are printed beside them).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double one = 0.0;
  double five = 0.0;
  double fifteen = 0.0;
  if (!(in >> one >> five >> fifteen)) return "unavailable (/proc/loadavg unreadable)";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", one, five, fifteen);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::fprintf(stderr, "usage: lastmile-bench-sim [SHIPS_DIR]  (default: %s/scenarios/ships)\n",
                 LASTMILE_SOURCE_DIR);
    return 2;
  }
  const std::filesystem::path ships =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::path(LASTMILE_SOURCE_DIR) / "scenarios" / "ships";
  try {
    double sink = 0.0;
    std::printf("load average before: %s\n", load_average().c_str());
    const sim::ShipParams kcs = lastmile::shipfile::load_ship_file(ships / "kcs.json");
    const sim::ShipParams kvlcc2 = lastmile::shipfile::load_ship_file(ships / "kvlcc2_model.json");
    const double kcs_speed_mps = lastmile::core::kn_to_mps(18.0);
    sim::EnvSample full;
    full.wind_speed_mps = lastmile::core::kn_to_mps(25.0);
    full.wind_from_rad = deg_to_rad(60.0);
    full.current_speed_mps = lastmile::core::kn_to_mps(1.5);
    full.current_set_rad = deg_to_rad(120.0);
    full.depth_m = 1.5 * kcs.draft_m;
    const sim::WaveField wave = sim::regular_wave(1.5, 9.0, deg_to_rad(30.0));
    const Spread full_rate = steps_per_second(kcs, full, wave, kcs_speed_mps, false, sink);
    const Spread gust_rate = steps_per_second(kcs, full, wave, kcs_speed_mps, true, sink);
    const Spread calm_rate =
        steps_per_second(kcs, sim::EnvSample{}, sim::calm_sea(), kcs_speed_mps, false, sink);
    std::printf("own-ship model, RK4, one core (%s, %ld steps at each of %d stack placements "
                "%zu B apart; best placement, worst in brackets):\n",
                kcs.name.c_str(), kThroughputSteps, kPlacements, kPlacementStep_B);
    std::printf(
        "  wind, current, shallow water (h/T 1.5), regular waves: %.3g vessel-steps/s (%.3g)"
        "   (target >= %.0e)\n",
        full_rate.best, full_rate.worst, kTargetStepsPerSecond);
    std::printf(
        "  the same in gusts (the wind's speed new every step):  %.3g vessel-steps/s (%.3g)"
        "   (target >= %.0e)\n",
        gust_rate.best, gust_rate.worst, kTargetStepsPerSecond);
    std::printf(
        "  calm deep water:                                      %.3g vessel-steps/s (%.3g)"
        "   (target >= %.0e)\n",
        calm_rate.best, calm_rate.worst, kTargetStepsPerSecond);
    for (const std::size_t group : {std::size_t{2}, std::size_t{4}}) {
      double lanes = 0.0;
      const Spread lanes_full_rate =
          lanes_steps_per_second(kcs, full, wave, kcs_speed_mps, false, group, lanes, sink);
      const double full_lanes = lanes;
      const Spread lanes_gust_rate =
          lanes_steps_per_second(kcs, full, wave, kcs_speed_mps, true, group, lanes, sink);
      const double gust_lanes = lanes;
      const Spread lanes_calm_rate = lanes_steps_per_second(
          kcs, sim::EnvSample{}, sim::calm_sea(), kcs_speed_mps, false, group, lanes, sink);
      if (group == 2) {
        std::printf("two ships at a time, side by side (step_pair(), vector lanes; the same bits "
                    "as step()):\n");
      } else {
        std::printf("four ships at a time, side by side (step_four(), %s; the same bits as "
                    "step()):\n",
                    sim::detail::four_lanes_available()
                        ? "four AVX2 lanes"
                        : "no AVX2 here: two pairs by step_pair()");
      }
      std::printf(
          "  wind, current, shallow water (h/T 1.5), regular waves: %.3g vessel-steps/s (%.3g)"
          "   (target >= %.0e; %.0f %% in the lanes; best %.2f times step()'s best)\n",
          lanes_full_rate.best, lanes_full_rate.worst, kTargetStepsPerSecond,
          100.0 * full_lanes, lanes_full_rate.best / full_rate.best);
      std::printf(
          "  the same in gusts (the wind's speed new every step):  %.3g vessel-steps/s (%.3g)"
          "   (target >= %.0e; %.0f %% in the lanes; best %.2f times step()'s best)\n",
          lanes_gust_rate.best, lanes_gust_rate.worst, kTargetStepsPerSecond,
          100.0 * gust_lanes, lanes_gust_rate.best / gust_rate.best);
      std::printf(
          "  calm deep water:                                      %.3g vessel-steps/s (%.3g)"
          "   (target >= %.0e; %.0f %% in the lanes; best %.2f times step()'s best)\n",
          lanes_calm_rate.best, lanes_calm_rate.worst, kTargetStepsPerSecond, 100.0 * lanes,
          lanes_calm_rate.best / calm_rate.best);
    }
    const TrialTiming rk4 = trial_times_ms(kvlcc2, sim::Integrator::rk4, sink);
    const Spread& t = rk4.ms;
    std::printf("%s turning trial, %.0f deg rudder, %.0f s at dt %.2f s (%ld RK4 steps):\n",
                kvlcc2.name.c_str(), kTrialRudder_deg, kTrialDuration_s, kTrialDt_s,
                kTrialSteps);
    std::printf("  %.3f ms (%.3f), best of %d runs at each placement   (target <= %.0f ms)\n",
                t.best, t.worst, kTrialRepetitions, kTargetTrial_ms);
    const Spread floor = trial_floor_ms(kvlcc2, sink);
    std::printf("  its floor: the same %ld RK4 steps of surge, sway and yaw alone, by the same "
                "force kernels, nothing else done:\n  %.3f ms (%.3f)   (no RK4 run of the trial "
                "by these kernels takes less on this machine)\n",
                kTrialSteps, floor.best, floor.worst);
    const TrialTiming heun = trial_times_ms(kvlcc2, sim::Integrator::heun, sink);
    std::printf("  the same trial by Heun (two stages a step, second order; RK4 is the model's "
                "integrator):\n  %.3f ms (%.3f); it ends %.2g m from RK4's end\n",
                heun.ms.best, heun.ms.worst, std::hypot(heun.x_m - rk4.x_m, heun.y_m - rk4.y_m));
    std::printf("load average after: %s (2 cores are shared: take the best of several runs)\n",
                load_average().c_str());
    std::printf("(checksum %.6g)\n", sink);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lastmile-bench-sim: %s\n", e.what());
    return 1;
  }
}
