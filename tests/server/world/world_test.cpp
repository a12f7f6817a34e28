#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "support/allocation_count.hpp"
#include "world_test_support.hpp"

namespace lastmile::world {
namespace {

using test::add_ship;
using test::count_events;
using test::salerno;

// a small busy world: an own ship with a tug, traffic on routes, wind with gusts and waves
WorldState busy_world() {
  WorldState world = make_world_state(0.02, 42);
  world.weather.wind_speed_mps = 12.0;
  world.weather.gust_amplitude_mps = 3.0;
  world.weather.sea = {SeaKind::irregular, 1.5, 7.0, 3.5, 3.3, 2};
  const VesselId own = add_ship(world, VesselRole::own, "kcs", -3000.0, 2000.0, 5.0, 4.0);
  const VesselId tug = add_ship(world, VesselRole::tug, "tug", -3000.0, 2100.0, 5.0, 0.0);
  assign_tug(world, tug, own, TugMode::pull, -110.0, 0.0, core::kPi);
  find_vessel(world, tug)->tug.force_order_N = 200000.0;
  for (int i = 0; i < 6; ++i) {
    const double north_m = -4500.0 - 400.0 * i;
    const VesselId id = add_ship(world, VesselRole::traffic, i % 2 ? "kcs" : "tug", north_m,
                                 -2000.0, 1.57, 4.0);
    find_vessel(world, id)->route.waypoints = {{north_m + 300.0, 0.0, 5.0}, {north_m, 2000.0, 3.0}};
  }
  return world;
}

bool same_bits(const sim::ShipState& a, const sim::ShipState& b) {
  const double x[] = {a.north_m, a.east_m, a.psi_rad, a.u_mps, a.v_mps, a.r_radps, a.delta_rad,
                      a.n_rps, a.seakeeping.z_m, a.seakeeping.phi_rad};
  const double y[] = {b.north_m, b.east_m, b.psi_rad, b.u_mps, b.v_mps, b.r_radps, b.delta_rad,
                      b.n_rps, b.seakeeping.z_m, b.seakeeping.phi_rad};
  return std::memcmp(x, y, sizeof x) == 0;
}

TEST_CASE("two runs of the same world are bit-identical, and a copy is a save") {
  World stepper(salerno());
  WorldState first = busy_world();
  WorldState second = busy_world();
  std::vector<Event> events_first;
  std::vector<Event> events_second;
  for (int i = 0; i < 1500; ++i) stepper.step(first, events_first);
  World other_stepper(salerno());
  for (int i = 0; i < 1500; ++i) other_stepper.step(second, events_second);
  REQUIRE(first.vessels.size() == second.vessels.size());
  for (std::size_t k = 0; k < first.vessels.size(); ++k) {
    CHECK(same_bits(first.vessels[k].state, second.vessels[k].state));
  }
  CHECK(events_first.size() == events_second.size());
  WorldState saved = first;
  for (int i = 0; i < 1500; ++i) {
    stepper.step(first, events_first);
    other_stepper.step(saved, events_second);
  }
  REQUIRE(first.vessels.size() == saved.vessels.size());
  for (std::size_t k = 0; k < first.vessels.size(); ++k) {
    CHECK(same_bits(first.vessels[k].state, saved.vessels[k].state));
  }
  CHECK(first.weather.gust_mps == saved.weather.gust_mps);
  CHECK(first.vessels[0].state.north_m != busy_world().vessels[0].state.north_m);
}

TEST_CASE("ships of one model, stepped four and two at a time, move as each would alone") {
  // seven KCS and a tug on their routes in wind and waves, far apart; each also alone in a
  // world of its own with the same weather (the world steps ships of one model in fours and
  // pairs)
  constexpr int kVessels = 8;
  const auto place = [](WorldState& world, int i) {
    const double north_m = -4200.0 - 900.0 * i;
    const VesselId id = add_ship(world, VesselRole::traffic, i == 7 ? "tug" : "kcs", north_m,
                                 -2500.0 + 150.0 * i, 1.4 + 0.1 * i, 3.5 + 0.5 * i);
    find_vessel(world, id)->route.waypoints = {{north_m + 400.0, -500.0, 5.0},
                                               {north_m - 200.0, 1500.0, 3.0}};
  };
  const auto weather = [](WorldState& world) {
    world.weather.wind_speed_mps = 11.0;
    world.weather.gust_amplitude_mps = 2.5;
    world.weather.sea = {SeaKind::irregular, 1.2, 6.5, 3.0, 3.3, 3};
  };
  WorldState together = make_world_state(0.05, 7);
  weather(together);
  for (int i = 0; i < kVessels; ++i) place(together, i);
  WorldState unpaired = together;
  World stepper(salerno());
  std::vector<Event> events;
  test::run_for(stepper, together, 120.0, events);
  // seven KCS: four, a pair and one alone, and the tug alone
  CHECK(stepper.lanes_last_step() == 6);
  World alone_stepper(salerno());
  alone_stepper.step_in_lanes(false);
  test::run_for(alone_stepper, unpaired, 120.0, events);
  CHECK(alone_stepper.lanes_last_step() == 0);
  for (int i = 0; i < kVessels; ++i) {
    CAPTURE(i);
    CHECK(same_bits(together.vessels[static_cast<std::size_t>(i)].state,
                    unpaired.vessels[static_cast<std::size_t>(i)].state));
  }
  for (int i = 0; i < kVessels; ++i) {
    CAPTURE(i);
    WorldState alone = make_world_state(0.05, 7);
    weather(alone);
    place(alone, i);
    test::run_for(stepper, alone, 120.0, events);
    CHECK(stepper.lanes_last_step() == 0);
    CHECK(same_bits(together.vessels[static_cast<std::size_t>(i)].state, alone.vessels[0].state));
    CHECK(alone.vessels[0].state.u_mps > 1.0);
  }
}

TEST_CASE("a NaN in one ship's state freezes that ship with an event and the others go on") {
  World stepper(salerno());
  WorldState world = busy_world();
  std::vector<Event> events;
  for (int i = 0; i < 100; ++i) stepper.step(world, events);
  Vessel& victim = world.vessels[3];
  const double north_before = victim.state.north_m;
  victim.state.u_mps = std::numeric_limits<double>::quiet_NaN();
  const double other_before = world.vessels[4].state.east_m;
  events.clear();
  for (int i = 0; i < 100; ++i) stepper.step(world, events);
  CHECK(world.vessels[3].frozen);
  CHECK(count_events(events, EventKind::vessel_frozen) == 1);
  CHECK(world.vessels[3].state.north_m == north_before);
  CHECK(std::isfinite(world.vessels[3].state.u_mps));
  CHECK(world.vessels[4].state.east_m != other_before);
  CHECK_FALSE(world.vessels[4].frozen);
}

TEST_CASE("a failure is raised once when it starts and the engine order no longer acts") {
  World stepper(salerno());
  WorldState world = make_world_state(0.05, 1);
  const VesselId id = add_ship(world, VesselRole::own, "kcs", -4000.0, 0.0, 0.0, 5.0);
  find_vessel(world, id)->failures.engine = true;
  std::vector<Event> events;
  test::run_for(stepper, world, 60.0, events);
  CHECK(count_events(events, EventKind::failure) == 1);
  CHECK(find_vessel(world, id)->state.n_rps < 0.5);
  CHECK(find_vessel(world, id)->state.u_mps < 5.0);
}

TEST_CASE("a tick does not allocate once the buffers have grown") {
  World stepper(salerno());
  WorldState world = busy_world();
  std::vector<Event> events;
  events.reserve(1000);
  for (int i = 0; i < 10; ++i) stepper.step(world, events);
  const long before = lastmile::testing::allocations_so_far();
  REQUIRE(before > 0);  // the counter sees the set-up's allocations, so it counts at all
  for (int i = 0; i < 500; ++i) stepper.step(world, events);
  CHECK(lastmile::testing::allocations_so_far() - before == 0);
}

}  // namespace
}  // namespace lastmile::world
