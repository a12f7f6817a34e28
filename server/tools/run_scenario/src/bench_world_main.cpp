// lastmile-bench-world [--ticks N] [--traffic N]
// A benchmark, not a test: 1000 traffic vessels and 4 own ships on routes in the Salerno
// approaches, with contact and rule checks, stepped by a Session in lockstep at 50 Hz on one
// core; prints the tick time p50, p99 and max, then the fast-time factor of the busy-port
// scenario. The crowded port's world then ticks on its own (world::World, without the
// session) twice in turn, with the vessels of one ship model stepped four and two at a time
// (sim::step_four(), sim::step_pair()) and every vessel alone, and says whether both end in
// the same bits.
// Output is JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lastmile/session/scenario_loader.hpp"
#include "lastmile/session/session.hpp"

namespace {

using namespace lastmile;
using Clock = std::chrono::steady_clock;

constexpr int kOwnShips = 4;
constexpr double kGridSpacing_m = 400.0;

std::string repo_path(const std::string& relative) {
  const char* root = std::getenv("LASTMILE_SOURCE_DIR");
  return std::string(root != nullptr ? root : LASTMILE_BENCH_SOURCE_DIR) + "/" + relative;
}

// the default scenario with `traffic` vessels in a grid south of the port and 4 own ships
std::shared_ptr<const session::SessionSetup> crowded_setup(int traffic) {
  const session::Scenario scenario = session::load_scenario(repo_path("scenarios/salerno_default.json"));
  auto setup = std::make_shared<session::SessionSetup>(*session::build_session_setup(scenario, world::kDefaultTick_s));
  const auto& kcs = setup->ship_types.at("kcs");
  const int columns = 40;
  for (int i = 0; i < traffic; ++i) {
    const double north_m = -4000.0 - kGridSpacing_m * (i / columns);
    const double east_m = -8000.0 + kGridSpacing_m * (i % columns);
    world::Vessel vessel = world::make_vessel(world::VesselRole::traffic, "traffic " + std::to_string(i), kcs,
                                              north_m, east_m, core::kPi / 2.0, 3.0);
    vessel.route.waypoints = {{north_m, east_m + 5000.0, 3.0}};
    world::add_vessel(setup->initial.world, std::move(vessel));
    setup->initial.vessel_types.push_back("kcs");
  }
  for (int i = 1; i < kOwnShips; ++i) {
    const double north_m = -600.0 - 300.0 * i;
    world::Vessel vessel = world::make_vessel(world::VesselRole::own, "own " + std::to_string(i), kcs,
                                              north_m, 3500.0, 1.5 * core::kPi, 3.0);
    vessel.route.waypoints = {{north_m, 0.0, 3.0}};
    world::add_vessel(setup->initial.world, std::move(vessel));
    setup->initial.vessel_types.push_back("kcs");
  }
  return setup;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[index];
}

nlohmann::json bench_ticks(int traffic, int ticks) {
  session::Session session(crowded_setup(traffic));
  std::vector<double> times_ms;
  times_ms.reserve(static_cast<std::size_t>(ticks));
  session::SessionEvent event;
  for (int i = 0; i < ticks; ++i) {
    const auto start = Clock::now();
    session.run_ticks(1);
    times_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    while (session.pop_event(event)) {
    }
  }
  return {{"vessels", session.state().world.vessels.size()},
          {"ticks", ticks},
          {"tick_p50_ms", percentile(times_ms, 0.5)},
          {"tick_p99_ms", percentile(times_ms, 0.99)},
          {"tick_max_ms", percentile(times_ms, 1.0)},
          {"target_p99_ms", 5.0}};
}

// whether the vessels of a and b are in the same state, bit for bit
bool same_bits(const world::WorldState& a, const world::WorldState& b) {
  if (a.vessels.size() != b.vessels.size()) return false;
  for (std::size_t i = 0; i < a.vessels.size(); ++i) {
    const sim::ShipState& x = a.vessels[i].state;
    const sim::ShipState& y = b.vessels[i].state;
    const double xs[] = {x.north_m, x.east_m, x.psi_rad, x.u_mps, x.v_mps, x.r_radps,
                         x.seakeeping.z_m, x.seakeeping.phi_rad, x.seakeeping.theta_rad};
    const double ys[] = {y.north_m, y.east_m, y.psi_rad, y.u_mps, y.v_mps, y.r_radps,
                         y.seakeeping.z_m, y.seakeeping.phi_rad, y.seakeeping.theta_rad};
    if (std::memcmp(xs, ys, sizeof xs) != 0) return false;
  }
  return true;
}

// the crowded world's ticks by world::World alone, in lanes and each vessel alone, in turn
// (blocks of 100 ticks, so that both see the same machine); the median tick of each
nlohmann::json bench_lanes(int traffic, int ticks) {
  const std::shared_ptr<const session::SessionSetup> setup = crowded_setup(traffic);
  world::WorldState paired = setup->initial.world;
  world::WorldState alone = setup->initial.world;
  world::World paired_stepper(*setup->port);
  world::World alone_stepper(*setup->port);
  alone_stepper.step_in_lanes(false);
  paired_stepper.reserve(paired.vessels.size());
  alone_stepper.reserve(alone.vessels.size());
  std::vector<world::Event> events;
  std::vector<double> paired_ms;
  std::vector<double> alone_ms;
  constexpr int kBlock = 100;
  const auto block = [&](world::World& stepper, world::WorldState& state, int count) {
    const auto start = Clock::now();
    for (int i = 0; i < count; ++i) stepper.step(state, events);
    events.clear();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count() / count;
  };
  for (int done = 0; done < ticks; done += kBlock) {
    const int count = std::min(kBlock, ticks - done);
    paired_ms.push_back(block(paired_stepper, paired, count));
    alone_ms.push_back(block(alone_stepper, alone, count));
  }
  const double paired_p50 = percentile(paired_ms, 0.5);
  const double alone_p50 = percentile(alone_ms, 0.5);
  return {{"vessels", paired.vessels.size()},
          {"ticks", ticks},
          {"lanes_tick_p50_ms", paired_p50},
          {"alone_tick_p50_ms", alone_p50},
          {"lanes_over_alone", paired_p50 / alone_p50},
          {"same_bits", same_bits(paired, alone)}};
}

nlohmann::json bench_busy_port(int ticks) {
  session::Session session(session::load_scenario(repo_path("scenarios/salerno_busy_port.json")));
  session::SessionEvent event;
  const auto start = Clock::now();
  for (int i = 0; i < ticks; i += 50) {
    session.run_ticks(50);
    while (session.pop_event(event)) {
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double sim_s = world::sim_time_s(session.state().world);
  return {{"vessels", session.state().world.vessels.size()},
          {"sim_s", sim_s},
          {"wall_s", wall_s},
          {"fast_time_factor", sim_s / wall_s}};
}

}  // namespace

int main(int argc, char** argv) {
  int ticks = 3000;
  int traffic = 1000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    const int value = std::atoi(argv[i + 1]);
    if (arg == "--ticks" && value > 0) {
      ticks = value;
    } else if (arg == "--traffic" && value >= 0) {
      traffic = value;
    } else {
      std::cerr << "usage: lastmile-bench-world [--ticks N>0] [--traffic N>=0]\n";
      return 2;
    }
  }
  try {
    nlohmann::json out = {{"benchmark", "world"},
                          {"crowded", bench_ticks(traffic, ticks)},
                          {"crowded_world_lanes", bench_lanes(traffic, ticks)},
                          {"busy_port", bench_busy_port(ticks)}};
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& error) {
    std::cerr << "lastmile-bench-world: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
