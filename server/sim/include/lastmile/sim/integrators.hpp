#pragma once
/// \file integrators.hpp
/// Fixed-step integration of one ship. The continuous state (pose, velocities, anchor drag) is
/// advanced by the chosen integrator; the actuators (rudder, shaft, pitch, thrusters) are moved
/// exactly over the step by advance_actuators() first and interpolated linearly at the stages.
/// No heap allocation, no global state: the same inputs give bit-identical results.

#include <array>

#include "lastmile/sim/ship_model.hpp"
#include "lastmile/sim/ship_params.hpp"
#include "lastmile/sim/ship_state.hpp"

namespace lastmile::sim {

/// Integration scheme.
enum class Integrator {
  euler,  ///< explicit Euler, first order
  heun,   ///< Heun (explicit trapezoidal), second order
  rk4,    ///< classical Runge-Kutta, fourth order
};

/// Moves the actuators of `state` over `dt_s` towards the orders in `controls`: rudder at its
/// rate limit up to the hard-over angle, shaft speed through its first-order lag within
/// [min_rps, max_rps], pitch ratio (controllable pitch only) at its rate limit, thrusters along
/// their ramp, clamped to -1..1. Also lets go (at the hawse position) or weighs the anchor.
void advance_actuators(const ShipParams& params, ShipState& state, const ShipControls& controls,
                       double dt_s);

/// Advances `state` by one step of `dt_s` [s] (> 0) with the given integrator; heading is
/// wrapped into [0, 2 pi). Orders and environment are held constant over the step;
/// `env.time_s` is the time at the start of the step (the stages add their fraction of dt for
/// the wave phase), so the caller advances it. Pure apart from `state`: no allocation, no global
/// state, same inputs give the same bits. Any thread, one writer per state.
void step(const ShipParams& params, ShipState& state, const ShipControls& controls,
          const EnvSample& env, double dt_s, Integrator integrator);

/// Two RK4 step()s of two ships with the same parameters, each with its own state, controls
/// and environment: the same result, bit for bit, as step(params, a, controls_a, env_a, dt_s,
/// Integrator::rk4) and then the same for b. Where both ships run ahead without anchor, tug
/// forces or thrusters, their stages run side by side in the two lanes of a vector register
/// (faster than two step()s; heave, pitch and roll after them, in lanes too where both ships
/// are in the same sea); otherwise, and where a stage meets what only step() handles (rest,
/// astern, calm air), each ship is stepped by step(). Returns whether the lanes stepped the
/// pair. (`a` and `b` the same object: two step()s of it in a row.)
bool step_pair(const ShipParams& params, ShipState& a, const ShipControls& controls_a,
               const EnvSample& env_a, ShipState& b, const ShipControls& controls_b,
               const EnvSample& env_b, double dt_s);

/// One ship's part of step_four(): its state, which the step moves on, and its controls and
/// environment.
struct ShipStep {
  ShipState& state;
  const ShipControls& controls;
  const EnvSample& env;
};

/// Four RK4 step()s of four ships with the same parameters: the same result, bit for bit, as
/// step(params, s.state, s.controls, s.env, dt_s, Integrator::rk4) of each, in order. On a
/// processor with AVX2, where all four run as step_pair()'s lanes can, their stages run side by
/// side in the four lanes of one vector register; otherwise (and where a stage meets what only
/// step() handles) ships 0 and 1 and ships 2 and 3 go by step_pair(). Returns how many of the
/// four were stepped in lanes (4, 2 or 0). (A ship more than once: step()s in order.)
int step_four(const ShipParams& params, const std::array<ShipStep, 4>& ships, double dt_s);

}  // namespace lastmile::sim
