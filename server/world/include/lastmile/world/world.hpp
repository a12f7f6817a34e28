#pragma once
/// \file world.hpp
/// The world's step: one tick of every vessel and of everything that acts on them.
///
/// Order within a tick (all deterministic, vessels in id order):
///  1. the sea is rebuilt if its settings changed; the gust process advances;
///  2. failure changes are raised as events;
///  3. traffic controllers set the orders of vessels with a route;
///  4. tugs' actual forces follow their orders and become point forces on the assisted ships;
///  5. every free vessel (not external, frozen, moored or assisting as a tug) is stepped by
///     sim::step (RK4, dt from the state) in the environment sampled at its midship;
///     a non-finite result freezes it (vessel_frozen) at its last good pose;
///  6. assisting tugs are placed at their attachment points;
///  7. contacts: grounding, allision with structures, ship-ship collision (sort-and-sweep
///     broad phase, convex hull outlines in the narrow phase), each with its response;
///  8. port rules; 9. objectives; 10. tick + 1.
///
/// Events carry the tick at entry (the tick being stepped). No heap allocation inside a tick
/// once the scratch buffers have grown to the vessel count (the first step) and `out` has
/// capacity. Single thread: the session's simulation thread.

#include <cstddef>
#include <vector>

#include "lastmile/sim/ship_state.hpp"
#include "lastmile/world/event.hpp"
#include "lastmile/world/port.hpp"
#include "lastmile/world/world_state.hpp"

namespace lastmile::world {

/// Steps WorldStates in one port. Holds only scratch buffers (no simulation data), so one
/// World may step any number of states, and a copied state steps to the same result.
class World {
 public:
  /// A world in `port`, which must outlive it.
  explicit World(const Port& port);

  /// The port.
  const Port& port() const { return *port_; }

  /// Grows the scratch buffers for `vessel_count` vessels (so the next steps do not allocate).
  void reserve(std::size_t vessel_count);

  /// Whether step() steps the vessels of one ship model four or two at a time, side by side in
  /// vector lanes (sim::step_four(), sim::step_pair(); on by default) or every vessel alone.
  /// The results are the same bit for bit either way; off is for measuring what the lanes gain.
  void step_in_lanes(bool on) { lanes_ = on; }

  /// How many vessels the last step() stepped side by side in lanes; the other moving vessels
  /// stepped alone.
  std::size_t lanes_last_step() const { return lanes_last_step_; }

  /// Advances `state` by one tick of state.dt_s and appends the events raised to `out`.
  /// Never throws for a state whose weather passes weather_error().
  void step(WorldState& state, std::vector<Event>& out);

 private:
  struct SweepEntry {
    double min_north_m;
    double max_north_m;
    double east_m;
    double radius_m;
    std::size_t index;
  };

  // a vessel whose model steps this tick, with what it steps in
  struct Moving {
    std::size_t index;
    sim::EnvSample env;
    sim::ShipControls controls;
  };

  void apply_tug_forces(WorldState& state);
  void step_vessels(WorldState& state, std::vector<Event>& out);
  void step_models(WorldState& state);
  void place_tugs(WorldState& state);
  void ground_and_allide(WorldState& state, std::vector<Event>& out);
  void collide_vessels(WorldState& state, std::vector<Event>& out);

  const Port* port_;
  std::vector<sim::ShipState> before_;  // states at the start of the step
  std::vector<SweepEntry> sweep_;
  std::vector<Moving> moving_;       // this tick's stepping vessels, in vessel order
  std::vector<std::size_t> order_;   // entries of moving_ by ship model (step_models())
  bool lanes_ = true;                // see step_in_lanes()
  std::size_t lanes_last_step_ = 0;  // see lanes_last_step()
};

}  // namespace lastmile::world
