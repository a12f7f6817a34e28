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
};

constexpr AbCase kCases[] = {
    {"KVLCC2 model, 35 deg, dt 0.01 s (the trial's steps)", "kvlcc2_model.json", 1.179, 35.0,
     0.01, false, false},
    {"KCS 18 kn, 20 deg, calm deep water", "kcs.json", 9.26, 20.0, 0.05, false, false},
    {"KCS 18 kn, 20 deg, wind, current, h/T 1.5, regular wave", "kcs.json", 9.26, 20.0, 0.05,
     true, false},
    {"KCS 18 kn, 20 deg, the same in gusts (wind speed new every step)", "kcs.json", 9.26, 20.0,
     0.05, true, true},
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
  sim::ShipState state;
  state.u_mps = c.speed_mps;
  state.n_rps = sim::self_propulsion_rps(ship, c.speed_mps, env);
  state.pitch_ratio = ship.propeller.design_pitch_ratio;
  sim::ShipControls controls;
  controls.rps_order = state.n_rps;
  controls.pitch_ratio_order = ship.propeller.design_pitch_ratio;
  controls.rudder_order_rad = deg_to_rad(c.rudder_deg);
  lastmile::tools::WaveForcing forcing(ship, waves);
  const lastmile::tools::bench::GustTable wind_mps =
      lastmile::tools::bench::gust_table(env.wind_speed_mps, c.gusts);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < kSteps; ++k) {
    env.wind_speed_mps = lastmile::tools::bench::wind_at(wind_mps, k);
    forcing.prepare(env, state, static_cast<double>(k) * c.dt_s);
    sim::step(ship, state, controls, env, c.dt_s, sim::Integrator::rk4);
  }
  const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
  *checksum += state.north_m;
  return took.count();
}
