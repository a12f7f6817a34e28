#include "lastmile/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lastmile/sim/integrators.hpp"
#include "lastmile/world/contact.hpp"
#include "lastmile/world/tug.hpp"

namespace lastmile::world {

namespace {

bool finite_state(const sim::ShipState& s) {
  const double values[] = {s.north_m,        s.east_m,
                           s.psi_rad,        s.u_mps,
                           s.v_mps,          s.r_radps,
                           s.delta_rad,      s.n_rps,
                           s.pitch_ratio,    s.bow_thrust_ratio,
                           s.stern_thrust_ratio, s.anchor_north_m,
                           s.anchor_east_m,  s.seakeeping.z_m,
                           s.seakeeping.w_mps, s.seakeeping.phi_rad,
                           s.seakeeping.p_radps, s.seakeeping.theta_rad,
                           s.seakeeping.q_radps};
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// a tug riding at its attachment point (moved by the world, not by its own model)
bool is_assisting(const WorldState& state, const Vessel& vessel) {
  if (vessel.role != VesselRole::tug || vessel.tug.assisted == kNoVessel) return false;
  const Vessel* assisted = find_vessel(state, vessel.tug.assisted);
  return assisted != nullptr && assisted->active && !assisted->frozen;
}

// stops a vessel whose state is not finite at its last good pose
void freeze(Vessel& vessel, std::int64_t tick, std::vector<Event>& out) {
  const VesselMemory& memory = vessel.memory;
  Event event = make_event(tick, EventKind::vessel_frozen, Severity::critical, vessel.id,
                           memory.last_good_north_m, memory.last_good_east_m, 0.0);
  set_detail(event, "non-finite state");
  out.push_back(event);
  sim::ShipState rest;
  rest.north_m = memory.last_good_north_m;
  rest.east_m = memory.last_good_east_m;
  rest.psi_rad = memory.last_good_psi_rad;
  vessel.state = rest;
  vessel.frozen = true;
}

// one failure flag's change as an event
void report_failure(const Vessel& vessel, bool now, bool before, const char* name,
                    std::int64_t tick, std::vector<Event>& out) {
  if (now == before) return;
  Event event = make_event(tick, EventKind::failure, now ? Severity::warning : Severity::info,
                           vessel.id, vessel.state.north_m, vessel.state.east_m,
                           now ? 1.0 : 0.0);
  set_detail(event, name);
  out.push_back(event);
}

void report_failures(WorldState& state, std::vector<Event>& out) {
  for (Vessel& vessel : state.vessels) {
    const Failures& now = vessel.failures;
    Failures& seen = vessel.memory.failures_reported;
    if (!vessel.active || now == seen) continue;
    report_failure(vessel, now.engine, seen.engine, "engine", state.tick, out);
    report_failure(vessel, now.rudder, seen.rudder, "rudder", state.tick, out);
    report_failure(vessel, now.bow_thruster, seen.bow_thruster, "bow_thruster", state.tick, out);
    report_failure(vessel, now.stern_thruster, seen.stern_thruster, "stern_thruster", state.tick,
                   out);
    report_failure(vessel, now.blackout, seen.blackout, "blackout", state.tick, out);
    seen = now;
  }
}

// the orders as the failed equipment lets them act
sim::ShipControls effective_controls(const Vessel& vessel) {
  sim::ShipControls controls = vessel.controls;
  const Failures& f = vessel.failures;
  if (f.engine || f.blackout) controls.rps_order = 0.0;
  if (f.rudder || f.blackout) controls.rudder_order_rad = vessel.state.delta_rad;
  if (f.bow_thruster || f.blackout) controls.bow_thruster_order = 0.0;
  if (f.stern_thruster || f.blackout) controls.stern_thruster_order = 0.0;
  return controls;
}

// the wave forcing for this vessel, rebuilt when the sea, speed or heading moved on
const sim::SeakeepingExcitation* wave_excitation(Vessel& vessel, const Weather& weather) {
  if (!vessel.seakeeping || weather.waves.count == 0) return nullptr;
  const double speed_mps = vessel.state.u_mps;
  if (!vessel.wave_excitation_valid || vessel.wave_excitation_sea != weather.sea_revision ||
      !sim::seakeeping_excitation_is_current(vessel.wave_excitation, speed_mps,
                                             vessel.state.psi_rad)) {
    sim::build_seakeeping_excitation(vessel.wave_excitation, vessel.params->seakeeping,
                                     weather.waves, speed_mps, vessel.state.psi_rad);
    vessel.wave_excitation_valid = true;
    vessel.wave_excitation_sea = weather.sea_revision;
  }
  return &vessel.wave_excitation;
}

}  // namespace

World::World(const Port& port) : port_(&port) {}

void World::reserve(std::size_t vessel_count) {
  before_.reserve(vessel_count);
  sweep_.reserve(vessel_count);
  moving_.reserve(vessel_count);
  order_.reserve(vessel_count);
}

void World::step(WorldState& state, std::vector<Event>& out) {
  update_sea(state.weather);
  advance_gusts(state.weather, state.rng, state.dt_s);
  report_failures(state, out);
  apply_tug_forces(state);
  step_vessels(state, out);
  place_tugs(state);
  ground_and_allide(state, out);
  collide_vessels(state, out);
  check_channel_rule(*port_, state, out);
  check_speed_rule(*port_, state, out);
  check_tug_rule(*port_, state, out);
  check_close_quarters(state, out);
  check_objectives(*port_, state, out);
  for (Vessel& vessel : state.vessels) {
    if (vessel.frozen || !finite_state(vessel.state)) continue;
    vessel.memory.last_good_north_m = vessel.state.north_m;
    vessel.memory.last_good_east_m = vessel.state.east_m;
    vessel.memory.last_good_psi_rad = vessel.state.psi_rad;
  }
  ++state.tick;
}

void World::apply_tug_forces(WorldState& state) {
  for (Vessel& vessel : state.vessels) vessel.controls.point_force_count = 0;
  for (Vessel& tug : state.vessels) {
    if (!tug.active || tug.frozen || !is_assisting(state, tug)) continue;
    advance_tug_force(tug, state.dt_s);
    Vessel* assisted = find_vessel(state, tug.tug.assisted);
    sim::ShipControls& controls = assisted->controls;
    if (controls.point_force_count >= controls.point_forces.size()) continue;
    controls.point_forces[controls.point_force_count++] = tug_point_force(tug);
  }
}

void World::step_vessels(WorldState& state, std::vector<Event>& out) {
  const double time_s = sim_time_s(state);
  before_.resize(state.vessels.size());
  moving_.clear();
  for (std::size_t i = 0; i < state.vessels.size(); ++i) {
    Vessel& vessel = state.vessels[i];
    before_[i] = vessel.state;
    if (!vessel.active || vessel.frozen) continue;
    if (!finite_state(vessel.state)) {
      freeze(vessel, state.tick, out);
      before_[i] = vessel.state;
      continue;
    }
    if (vessel.role == VesselRole::external || is_assisting(state, vessel)) continue;
    if (vessel.moored) {
      vessel.state.u_mps = vessel.state.v_mps = vessel.state.r_radps = 0.0;
      continue;
    }
    sim::EnvSample env = sample(state.weather, *port_, vessel.state.north_m,
                                vessel.state.east_m, time_s);
    if (!vessel.route.waypoints.empty()) {
      update_route_follower(vessel, env, state.dt_s, state.traffic_gains, state.tick, out);
      if (!vessel.active || vessel.moored) continue;
    }
    env.wave_excitation = wave_excitation(vessel, state.weather);
    moving_.push_back({i, env, effective_controls(vessel)});
  }
  step_models(state);
  for (const Moving& m : moving_) {
    Vessel& vessel = state.vessels[m.index];
    if (!finite_state(vessel.state)) freeze(vessel, state.tick, out);
  }
}

// Every vessel of moving_ by one RK4 step: the vessels of one ship model four at a time by
// sim::step_four(), then two by sim::step_pair(), the last one alone (the same bits as one at a
// time; in calm water or wind about two thirds of the model's time in fours, three quarters in
// pairs), the rest one by one.
void World::step_models(WorldState& state) {
  lanes_last_step_ = 0;
  const auto params_of = [&](std::size_t m) {
    return state.vessels[moving_[m].index].params.get();
  };
  // moving_'s entries by ship model, in vessel order within one (a vessel's step does not
  // depend on the others', so the order changes no bits)
  order_.clear();
  for (std::size_t i = 0; i < moving_.size(); ++i) order_.push_back(i);
  if (lanes_) {
    std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
      const std::uintptr_t pa = reinterpret_cast<std::uintptr_t>(params_of(a));
      const std::uintptr_t pb = reinterpret_cast<std::uintptr_t>(params_of(b));
      return pa != pb ? pa < pb : a < b;
    });
  }
  const auto ship_step = [&](std::size_t m) {
    Moving& entry = moving_[m];
    return sim::ShipStep{state.vessels[entry.index].state, entry.controls, entry.env};
  };
  std::size_t next = 0;
  while (next < order_.size()) {
    const sim::ShipParams& params = *params_of(order_[next]);
    std::size_t same = 1;
    while (lanes_ && next + same < order_.size() && params_of(order_[next + same]) == &params) {
      ++same;
    }
    for (; same >= 4; same -= 4, next += 4) {
      lanes_last_step_ += static_cast<std::size_t>(sim::step_four(
          params,
          {ship_step(order_[next]), ship_step(order_[next + 1]), ship_step(order_[next + 2]),
           ship_step(order_[next + 3])},
          state.dt_s));
    }
    if (same >= 2) {
      const sim::ShipStep a = ship_step(order_[next]);
      const sim::ShipStep b = ship_step(order_[next + 1]);
      if (sim::step_pair(params, a.state, a.controls, a.env, b.state, b.controls, b.env,
                         state.dt_s)) {
        lanes_last_step_ += 2;
      }
      same -= 2;
      next += 2;
    }
    if (same == 1) {
      const sim::ShipStep one = ship_step(order_[next]);
      sim::step(params, one.state, one.controls, one.env, state.dt_s, sim::Integrator::rk4);
      ++next;
    }
  }
}

void World::place_tugs(WorldState& state) {
  for (Vessel& tug : state.vessels) {
    if (!tug.active || tug.frozen || !is_assisting(state, tug)) continue;
    place_tug(tug, *find_vessel(state, tug.tug.assisted));
  }
}

}  // namespace lastmile::world
