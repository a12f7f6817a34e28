// The step loops that scripts/bench-sim-ab.sh times: compiled into one shared object per source
// tree (this file from the working tree, the sim, core, shipfile and wave forcing sources from
// the tree being timed), so that two revisions run in one process and share its machine state.
// Uses only the model's public interface, which both revisions must have; so it sets up its
// cases itself rather than through lastmile-bench-sim's code, which BASE_REV may lack (the
// full environment is the benchmark's).
#include <chrono>
#include <filesystem>
#include <string>

#include "lastmile/core/units.hpp"
#include "lastmile/shipfile/ship_file.hpp"
#include "lastmile/sim/integrators.hpp"
#include "lastmile/sim/propulsion.hpp"
#include "lastmile/tools/wave_forcing.hpp"
#include "../src/bench_gusts.hpp"

namespace {

using lastmile::core::deg_to_rad;
namespace sim = lastmile::sim;

/// Steps per timed run (the 250 s model trial at dt = 0.01 s has as many).
constexpr long kSteps = 25000;

/// One case: a ship, its speed, rudder order, step and surroundings.
struct AbCase {
  const char* name;
  const char* ship_file;
  double speed_mps;
  double rudder_deg;
  double dt_s;
  bool full_environment;  // wind, current, shallow water and a regular wave
  bool gusts;             // the wind's speed new at every step (as in a session's weather)
  bool pair;              // two such ships by step_pair(), the rudder to either side (as many
                          // vessel-steps: half as many pair steps)
};

constexpr AbCase kCases[] = {
    {"KVLCC2 model, 35 deg, dt 0.01 s (the trial's steps)", "kvlcc2_model.json", 1.179, 35.0,
     0.01, false, false, false},
    {"KCS 18 kn, 20 deg, calm deep water", "kcs.json", 9.26, 20.0, 0.05, false, false, false},
    {"KCS 18 kn, 20 deg, wind, current, h/T 1.5, regular wave", "kcs.json", 9.26, 20.0, 0.05,
     true, false, false},
    {"KCS 18 kn, 20 deg, the same in gusts (wind speed new every step)", "kcs.json", 9.26, 20.0,
     0.05, true, true, false},
    {"two KCS by step_pair(), 18 kn, 20 deg each way, calm deep water", "kcs.json", 9.26, 20.0,
     0.05, false, false, true},
    {"two KCS by step_pair(), 18 kn, 20 deg each way, wind, current, h/T 1.5, regular wave",
     "kcs.json", 9.26, 20.0, 0.05, true, false, true},
};

}  // namespace

/// Number of cases lastmile_ab_run() knows.
extern "C" int lastmile_ab_cases() { return static_cast<int>(std::size(kCases)); }

/// The name of case `index`, for the driver's report.
extern "C" const char* lastmile_ab_case_name(int index) { return kCases[index].name; }

/// RK4 steps per timed run.
extern "C" long lastmile_ab_steps() { return kSteps; }

/// Times kSteps RK4 steps of case `index` with the ship files in `ships_dir`; adds the final
/// north position to `checksum` (the same in builds that give the same bits). Milliseconds.
extern "C" double lastmile_ab_run(const char* ships_dir, int index, double* checksum) {
  const AbCase& c = kCases[index];
  const sim::ShipParams ship =
      lastmile::shipfile::load_ship_file(std::filesystem::path(ships_dir) / c.ship_file);
  sim::EnvSample env;
  sim::WaveField waves = sim::calm_sea();
  if (c.full_environment) {
    env.wind_speed_mps = lastmile::core::kn_to_mps(25.0);
    env.wind_from_rad = deg_to_rad(60.0);
    env.current_speed_mps = lastmile::core::kn_to_mps(1.5);
    env.current_set_rad = deg_to_rad(120.0);
    env.depth_m = 1.5 * ship.draft_m;
    waves = sim::regular_wave(1.5, 9.0, deg_to_rad(30.0));
  }
  const int ships = c.pair ? 2 : 1;
  sim::ShipState state[2];
  sim::ShipControls controls[2];
  for (int i = 0; i < ships; ++i) {
    state[i].u_mps = c.speed_mps;
    state[i].n_rps = sim::self_propulsion_rps(ship, c.speed_mps, env);
    state[i].pitch_ratio = ship.propeller.design_pitch_ratio;
    controls[i].rps_order = state[i].n_rps;
    controls[i].pitch_ratio_order = ship.propeller.design_pitch_ratio;
    controls[i].rudder_order_rad = deg_to_rad(i == 0 ? c.rudder_deg : -c.rudder_deg);
  }
  lastmile::tools::WaveForcing forcing[2] = {{ship, waves}, {ship, waves}};
  sim::EnvSample envs[2] = {env, env};
  const lastmile::tools::bench::GustTable wind_mps =
      lastmile::tools::bench::gust_table(env.wind_speed_mps, c.gusts);
  const long steps = kSteps / ships;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    for (int i = 0; i < ships; ++i) {
      envs[i].wind_speed_mps = lastmile::tools::bench::wind_at(wind_mps, k + 17 * i);
      forcing[i].prepare(envs[i], state[i], static_cast<double>(k) * c.dt_s);
    }
    if (c.pair) {
      sim::step_pair(ship, state[0], controls[0], envs[0], state[1], controls[1], envs[1],
                     c.dt_s);
    } else {
      sim::step(ship, state[0], controls[0], envs[0], c.dt_s, sim::Integrator::rk4);
    }
  }
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  *checksum += state[0].north_m + state[1].north_m;
  return took.count();
}
