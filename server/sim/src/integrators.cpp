#include "lastmile/sim/integrators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include "fast_math.hpp"
#include "lastmile/core/angles.hpp"
#include "lastmile/sim/waves.hpp"
#include "model_detail.hpp"
#include "seakeeping_kernels.hpp"

// step() is compiled twice on x86-64, for AVX2 and for the x86-64 baseline (SSE2), and the one
// the processor can run is chosen as the program loads (GCC's target_clones, an ifunc). AVX2
// without FMA: the same IEEE operations in the same order, so the same bits on every machine (a
// forked session replays its command log on whichever runs it; FMA would round differently).
// What AVX2 saves is the register copies of SSE2's two-operand instructions: 14 % fewer in a
// step, and steps of the KCS 2 to 6 % faster. Not step_pair(): with 15 % fewer, its lanes ran
// slower so in waves in four builds of five (server/tools/README.md: where code lies counts).
// Not under ThreadSanitizer: with GCC 12 a program whose ifunc resolver is built with
// -fsanitize=thread dies before main (the resolver runs before the TSan runtime is set up).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
#define LASTMILE_SIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define LASTMILE_SIM_CLONES
#endif

// step_four()'s four lanes (step_four_lanes()) are compiled for AVX2 where GCC builds for x86-64
// (the processor is asked before they run), and left out elsewhere.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LASTMILE_SIM_FOUR_LANES 1
#define LASTMILE_SIM_AVX2 __attribute__((target("avx2")))
#endif

namespace lastmile::sim {

namespace {

// the number of wave terms of a sample's excitation (0 in calm water)
std::size_t wave_terms(const EnvSample& env) {
  return env.wave_excitation != nullptr ? env.wave_excitation->count : 0;
}

// moves `value` towards `target` by at most `max_change`
double move_towards(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}

// heave, pitch and roll `w` set to `base` plus h * k (SeakeepingState or on each lane)
template <class S>
[[gnu::always_inline]] inline void set_seakeeping(S& w, const S& bw, const S& kw, double h) {
  w.z_m = bw.z_m + h * kw.z_m;
  w.w_mps = bw.w_mps + h * kw.w_mps;
  w.phi_rad = bw.phi_rad + h * kw.phi_rad;
  w.p_radps = bw.p_radps + h * kw.p_radps;
  w.theta_rad = bw.theta_rad + h * kw.theta_rad;
  w.q_radps = bw.q_radps + h * kw.q_radps;
}

// the pose and velocities of `s` set to those of `base` plus h * k (S: ShipState or the lanes'
// PairState, K: StateDot or the lanes' rates)
template <class S, class K>
[[gnu::always_inline]] inline void set_motion(S& s, const S& base, const K& k, double h) {
  s.north_m = base.north_m + h * k.north_mps;
  s.east_m = base.east_m + h * k.east_mps;
  s.psi_rad = base.psi_rad + h * k.psi_radps;
  s.u_mps = base.u_mps + h * k.u_mps2;
  s.v_mps = base.v_mps + h * k.v_mps2;
  s.r_radps = base.r_radps + h * k.r_radps2;
}

// the continuous part of `s` set to that of `base` plus h * k; everything else left as it is
// (the stages rewrite one state in place instead of copying whole states)
// (the anchor and the heave, pitch and roll only with `extras`: without, their rates are zero
// at every stage and their values stay those of `base`, which `s` already holds)
[[gnu::always_inline]]
inline void set_continuous(ShipState& s, const ShipState& base, const StateDot& k, double h,
                           bool extras) {
  set_motion(s, base, k, h);
  if (!extras) return;
  s.anchor_north_m = base.anchor_north_m + h * k.anchor_north_mps;
  s.anchor_east_m = base.anchor_east_m + h * k.anchor_east_mps;
  set_seakeeping(s.seakeeping, base.seakeeping, k.seakeeping, h);
}

// rudder, shaft and pitch at fraction c of the step, linear between the start and the end
// (S: ShipState or the lanes' PairState)
template <class S>
[[gnu::always_inline]] inline void interpolate_rudder_and_shaft(S& s, const S& start,
                                                                const S& end, double c) {
  s.delta_rad = start.delta_rad + c * (end.delta_rad - start.delta_rad);
  s.n_rps = start.n_rps + c * (end.n_rps - start.n_rps);
  s.pitch_ratio = start.pitch_ratio + c * (end.pitch_ratio - start.pitch_ratio);
}

// actuator positions at fraction c of the step, linear between the start and the end
[[gnu::always_inline]]
inline void interpolate_actuators(ShipState& s, const ShipState& start, const ShipState& end,
                                 double c) {
  interpolate_rudder_and_shaft(s, start, end, c);
  s.bow_thrust_ratio = start.bow_thrust_ratio + c * (end.bow_thrust_ratio - start.bow_thrust_ratio);
  s.stern_thrust_ratio =
      start.stern_thrust_ratio + c * (end.stern_thrust_ratio - start.stern_thrust_ratio);
}

// the RK4 weighted sum (x1 + x4) / 6 + (x2 + x3) 2/6 of four stages' rates
template <class T>
[[gnu::always_inline]] inline T rk4_weighted(T x1, T x2, T x3, T x4) {
  constexpr double w1 = 1.0 / 6.0;
  constexpr double w2 = 2.0 / 6.0;
  return (x1 + x4) * w1 + (x2 + x3) * w2;
}

// rk4_weighted() of the stages' heave, pitch and roll rates (SeakeepingState or on each lane)
template <class S>
[[gnu::always_inline]] inline S rk4_sum(const S& ka, const S& kb, const S& kc, const S& kd) {
  const auto sum = rk4_weighted<decltype(ka.z_m)>;
  S s;
  s.z_m = sum(ka.z_m, kb.z_m, kc.z_m, kd.z_m);
  s.w_mps = sum(ka.w_mps, kb.w_mps, kc.w_mps, kd.w_mps);
  s.phi_rad = sum(ka.phi_rad, kb.phi_rad, kc.phi_rad, kd.phi_rad);
  s.p_radps = sum(ka.p_radps, kb.p_radps, kc.p_radps, kd.p_radps);
  s.theta_rad = sum(ka.theta_rad, kb.theta_rad, kc.theta_rad, kd.theta_rad);
  s.q_radps = sum(ka.q_radps, kb.q_radps, kc.q_radps, kd.q_radps);
  return s;
}

// rk4_weighted() of the stages' pose and velocity rates into s (K: StateDot or the lanes')
template <class K>
[[gnu::always_inline]] inline void rk4_motion_sum(K& s, const K& a, const K& b, const K& c,
                                                  const K& d) {
  const auto sum = rk4_weighted<decltype(a.north_mps)>;
  s.north_mps = sum(a.north_mps, b.north_mps, c.north_mps, d.north_mps);
  s.east_mps = sum(a.east_mps, b.east_mps, c.east_mps, d.east_mps);
  s.psi_radps = sum(a.psi_radps, b.psi_radps, c.psi_radps, d.psi_radps);
  s.u_mps2 = sum(a.u_mps2, b.u_mps2, c.u_mps2, d.u_mps2);
  s.v_mps2 = sum(a.v_mps2, b.v_mps2, c.v_mps2, d.v_mps2);
  s.r_radps2 = sum(a.r_radps2, b.r_radps2, c.r_radps2, d.r_radps2);
}

// the RK4 weighted sum (a + d) / 6 + (b + c) 2/6 of the stage derivatives
[[gnu::always_inline]]
inline StateDot rk4_sum(const StateDot& a, const StateDot& b, const StateDot& c,
                        const StateDot& d, bool extras) {
  const auto sum = rk4_weighted<double>;
  StateDot s;
  rk4_motion_sum(s, a, b, c, d);
  if (!extras) return s;
  s.anchor_north_mps = sum(a.anchor_north_mps, b.anchor_north_mps, c.anchor_north_mps,
                           d.anchor_north_mps);
  s.anchor_east_mps = sum(a.anchor_east_mps, b.anchor_east_mps, c.anchor_east_mps,
                          d.anchor_east_mps);
  s.seakeeping = rk4_sum(a.seakeeping, b.seakeeping, c.seakeeping, d.seakeeping);
  return s;
}

// the Heun mean (a + b) / 2 of two stage derivatives
StateDot heun_sum(const StateDot& a, const StateDot& b) {
  StateDot s;
  s.north_mps = 0.5 * a.north_mps + 0.5 * b.north_mps;
  s.east_mps = 0.5 * a.east_mps + 0.5 * b.east_mps;
  s.psi_radps = 0.5 * a.psi_radps + 0.5 * b.psi_radps;
  s.u_mps2 = 0.5 * a.u_mps2 + 0.5 * b.u_mps2;
  s.v_mps2 = 0.5 * a.v_mps2 + 0.5 * b.v_mps2;
  s.r_radps2 = 0.5 * a.r_radps2 + 0.5 * b.r_radps2;
  s.anchor_north_mps = 0.5 * a.anchor_north_mps + 0.5 * b.anchor_north_mps;
  s.anchor_east_mps = 0.5 * a.anchor_east_mps + 0.5 * b.anchor_east_mps;
  const SeakeepingState& ka = a.seakeeping;
  const SeakeepingState& kb = b.seakeeping;
  s.seakeeping.z_m = 0.5 * ka.z_m + 0.5 * kb.z_m;
  s.seakeeping.w_mps = 0.5 * ka.w_mps + 0.5 * kb.w_mps;
  s.seakeeping.phi_rad = 0.5 * ka.phi_rad + 0.5 * kb.phi_rad;
  s.seakeeping.p_radps = 0.5 * ka.p_radps + 0.5 * kb.p_radps;
  s.seakeeping.theta_rad = 0.5 * ka.theta_rad + 0.5 * kb.theta_rad;
  s.seakeeping.q_radps = 0.5 * ka.q_radps + 0.5 * kb.q_radps;
  return s;
}

// rudder_angle() of the stages' rudder angle, recomputed only when the angle changes (the
// middle stages share theirs, and a steady rudder keeps its angle over whole steps)
class StageRudder {
 public:
  StageRudder(const ShipParams& params, const detail::ForceConstants& forces, double delta_rad)
      : params_(params),
        forces_(forces),
        angle_rad_(delta_rad),
        angle_(detail::rudder_angle(params, forces, delta_rad)) {}
  [[gnu::always_inline]] const detail::RudderAngle& at(double delta_rad) {
    if (delta_rad != angle_rad_) {
      angle_rad_ = delta_rad;
      angle_ = detail::rudder_angle(params_, forces_, delta_rad);
    }
    return angle_;
  }

 private:
  const ShipParams& params_;
  const detail::ForceConstants& forces_;
  double angle_rad_;
  detail::RudderAngle angle_;
};

void advance_thruster(const TunnelThrusterParams& t, double& ratio, double order, double dt_s) {
  if (!t.present) {
    ratio = 0.0;
    return;
  }
  ratio = move_towards(ratio, std::clamp(order, -1.0, 1.0), dt_s / t.ramp_time_s);
}

}  // namespace

void advance_actuators(const ShipParams& params, ShipState& state, const ShipControls& controls,
                       double dt_s) {
  const RudderParams& rudder = params.rudder;
  const double rudder_order =
      std::clamp(controls.rudder_order_rad, -rudder.max_angle_rad, rudder.max_angle_rad);
  state.delta_rad = move_towards(state.delta_rad, rudder_order, rudder.rate_radps * dt_s);
  // shaft: exact first-order lag over the step
  const PropellerParams& p = params.propeller;
  const double rps_order = std::clamp(controls.rps_order, p.min_rps, p.max_rps);
  if (state.n_rps != rps_order) {
    const double decay = std::exp(-dt_s / p.shaft_time_constant_s);
    state.n_rps = rps_order + (state.n_rps - rps_order) * decay;
  }
  if (p.pitch_kind == PitchKind::controllable) {
    const double pitch_order =
        std::clamp(controls.pitch_ratio_order, p.min_pitch_ratio, p.max_pitch_ratio);
    state.pitch_ratio = move_towards(state.pitch_ratio, pitch_order, p.pitch_rate_per_s * dt_s);
  } else {
    state.pitch_ratio = p.design_pitch_ratio;
  }
  advance_thruster(params.bow_thruster, state.bow_thrust_ratio, controls.bow_thruster_order, dt_s);
  advance_thruster(params.stern_thruster, state.stern_thrust_ratio,
                   controls.stern_thruster_order, dt_s);
  // anchor: let go at the hawse, or weighed (at once)
  const AnchorParams& a = params.anchor;
  if (controls.anchor_down && a.present && !state.anchor_deployed) {
    const double c = std::cos(state.psi_rad);
    const double s = std::sin(state.psi_rad);
    state.anchor_deployed = true;
    state.anchor_north_m = state.north_m + c * a.x_m - s * a.y_m;
    state.anchor_east_m = state.east_m + s * a.x_m + c * a.y_m;
  } else if (!controls.anchor_down && state.anchor_deployed) {
    state.anchor_deployed = false;
  }
}

namespace {

// step()'s work, compiled into each of its clones and into detail::step_baseline()
[[gnu::always_inline]]
inline void step_body(const ShipParams& params, ShipState& state, const ShipControls& controls,
                      const EnvSample& env, double dt_s, Integrator integrator) {
  ShipState end = state;
  advance_actuators(params, end, controls, dt_s);
  // the anchor state (let go / weighed) applies from the start of the step
  state.anchor_deployed = end.anchor_deployed;
  state.anchor_north_m = end.anchor_north_m;
  state.anchor_east_m = end.anchor_east_m;
  // `state` serves as the stage state from here on; `start` keeps the step's start
  const ShipState start = state;
  // the environment at the stage times (the wave phase moves with time)
  EnvSample env_mid = env;
  env_mid.time_s = env.time_s + 0.5 * dt_s;
  EnvSample env_end = env;
  env_end.time_s = env.time_s + dt_s;
  // heading cosine and sine: once per step (phase_sin_cos(), inline), rotated by the small
  // stage increments
  const SinCos heading_trig = phase_sin_cos(start.psi_rad);
  const detail::SinCos start_heading{heading_trig.sin, heading_trig.cos};
  // depth, current and wind direction hold over the step: their factors once, not per stage
  const detail::StepEnvironment& step_env = detail::step_environment(params, env);
  // heave, pitch and roll move only in waves or while they decay; the anchor only when down
  const SeakeepingExcitation* waves = env.wave_excitation;
  const bool seakeeping = !seakeeping_at_rest(wave_terms(env), start.seakeeping);
  const bool extras = seakeeping || start.anchor_deployed;
  StageRudder rudder(params, step_env.forces, state.delta_rad);
  // wave phases: those of the step's start, moved on to each later stage's place and time by
  // angle addition (one sine and cosine per wave component and step)
  const bool in_waves = wave_terms(env) > 0;
  WavePhases start_phases;
  WavePhases stage_phases;
  if (in_waves) wave_phases(*waves, start.north_m, start.east_m, env.time_s, start_phases);
  // always inline, as the stage helpers above: one body for the whole step
  const auto derivatives_at = [&](const EnvSample& e) __attribute__((always_inline)) {
    const detail::SinCos heading = detail::rotate(start_heading, state.psi_rad - start.psi_rad);
    const WavePhases* phases = nullptr;
    if (in_waves) {
      phases = &start_phases;
      // every stage after the first gets its own sample (env_mid, env_end), at its own place
      if (&e != &env) {
        advance_wave_phases(*waves, start_phases, state.north_m - start.north_m,
                            state.east_m - start.east_m, e.time_s - env.time_s, stage_phases);
        phases = &stage_phases;
      }
    }
    return detail::derivatives_with_heading(params, state, controls, e, step_env, seakeeping,
                                            phases, heading.cos, heading.sin,
                                            rudder.at(state.delta_rad));
  };
  switch (integrator) {
    case Integrator::euler: {
      const StateDot k1 = derivatives_at(env);
      set_continuous(state, start, k1, dt_s, extras);
      break;
    }
    case Integrator::heun: {
      const StateDot k1 = derivatives_at(env);
      set_continuous(state, start, k1, dt_s, extras);
      interpolate_actuators(state, start, end, 1.0);
      const StateDot k2 = derivatives_at(env_end);
      set_continuous(state, start, heun_sum(k1, k2), dt_s, true);
      break;
    }
    case Integrator::rk4: {
      const StateDot k1 = derivatives_at(env);
      set_continuous(state, start, k1, 0.5 * dt_s, extras);
      interpolate_actuators(state, start, end, 0.5);
      const StateDot k2 = derivatives_at(env_mid);
      // the third stage has the same actuator positions as the second
      set_continuous(state, start, k2, 0.5 * dt_s, extras);
      const StateDot k3 = derivatives_at(env_mid);
      set_continuous(state, start, k3, dt_s, extras);
      interpolate_actuators(state, start, end, 1.0);
      const StateDot k4 = derivatives_at(env_end);
      set_continuous(state, start, rk4_sum(k1, k2, k3, k4, extras), dt_s, extras);
      break;
    }
  }
  interpolate_actuators(state, start, end, 1.0);
  state.psi_rad = core::wrap_two_pi(state.psi_rad);
}

}  // namespace

LASTMILE_SIM_CLONES
void step(const ShipParams& params, ShipState& state, const ShipControls& controls,
          const EnvSample& env, double dt_s, Integrator integrator) {
  step_body(params, state, controls, env, dt_s, integrator);
}

namespace detail {

void step_baseline(const ShipParams& params, ShipState& state, const ShipControls& controls,
                   const EnvSample& env, double dt_s, Integrator integrator) {
  step_body(params, state, controls, env, dt_s, integrator);
}

}  // namespace detail

namespace {

using detail::Lanes;
using detail::Lanes2;

// N ships' continuous state and actuator positions, ship i in lane i (the part of step()'s stage
// state that the lanes carry: no anchor, no heave, pitch and roll)
template <std::size_t N>
struct LaneState {
  Lanes<N> north_m, east_m, psi_rad, u_mps, v_mps, r_radps;
  Lanes<N> delta_rad, n_rps, pitch_ratio;
};

template <std::size_t N>
[[gnu::always_inline]] inline LaneState<N> lane_state(const std::array<const ShipState*, N>& s) {
  using S = ShipState;
  using detail::gather;
  return {gather(s, &S::north_m),   gather(s, &S::east_m), gather(s, &S::psi_rad),
          gather(s, &S::u_mps),     gather(s, &S::v_mps),  gather(s, &S::r_radps),
          gather(s, &S::delta_rad), gather(s, &S::n_rps),  gather(s, &S::pitch_ratio)};
}

// whether step() of this ship over this step needs nothing that the lanes leave out: the
// anchor, tug or other point forces, running thrusters, and (as far as the start and end of the
// step tell) going astern or resting (`end`: the state after advance_actuators())
bool lanes_can_step(const ShipParams& params, const ShipState& state, const ShipState& end,
                    const ShipControls& controls) {
  const bool thrusters = params.bow_thruster.present || params.stern_thruster.present;
  return state.u_mps > 0.0 && state.n_rps >= 0.0 && end.n_rps >= 0.0 &&
         !state.anchor_deployed && !end.anchor_deployed && controls.point_force_count == 0 &&
         !(thrusters && (state.bow_thrust_ratio != 0.0 || state.stern_thrust_ratio != 0.0 ||
                         end.bow_thrust_ratio != 0.0 || end.stern_thrust_ratio != 0.0));
}

// the anchor's place of a ship after a step whose heave, pitch and roll moved: moved on by dt_s
// times its zero rates, as step() does (`ship` holds the step's start)
void keep_anchor_place(double dt_s, ShipState& ship) {
  const double still = dt_s * rk4_weighted(0.0, 0.0, 0.0, 0.0);
  ship.anchor_north_m = ship.anchor_north_m + still;
  ship.anchor_east_m = ship.anchor_east_m + still;
}

// The heave, pitch and roll of one ship of the lanes, stepped after them by step()'s scalar
// code (they do not couple into the lanes' motion): its rates at each RK4 stage, at the stage's
// place (from the lanes) and time, and its state moved on as step() does.
class LaneSeakeeping {
 public:
  LaneSeakeeping(const ShipParams& params, const ShipState& start, const EnvSample& env,
                 double dt_s)
      : env_(env),
        waves_(env.wave_excitation != nullptr ? *env.wave_excitation
                                              : params.derived.calm_excitation),
        start_(start.seakeeping),
        start_north_m_(start.north_m),
        start_east_m_(start.east_m) {
    moving_ = !seakeeping_at_rest(wave_terms(env), start.seakeeping);
    in_waves_ = wave_terms(env) > 0;
    if (!moving_) return;
    state_ = start_;
    mid_time_s_ = env.time_s + 0.5 * dt_s;
    end_time_s_ = env.time_s + dt_s;
    if (in_waves_) wave_phases(waves_, start.north_m, start.east_m, env.time_s, start_phases_);
  }

  // the rates of RK4 stage `stage` (0 to 3) with the midship point at north_m, east_m
  [[gnu::always_inline]] void rates(int stage, double north_m, double east_m) {
    const double time_s = stage == 0 ? env_.time_s : stage == 3 ? end_time_s_ : mid_time_s_;
    if (!in_waves_) {
      k_[stage] = seakeeping_derivatives(waves_, state_, north_m, east_m, time_s);
      return;
    }
    const WavePhases* phases = &start_phases_;
    if (stage != 0) {
      advance_wave_phases(waves_, start_phases_, north_m - start_north_m_,
                          east_m - start_east_m_, time_s - env_.time_s, stage_phases_);
      phases = &stage_phases_;
    }
    k_[stage] = seakeeping_derivatives(waves_, state_, *phases);
  }

  // the stage state after stage `stage`: the start moved on by h times its rates
  [[gnu::always_inline]] void advance(int stage, double h) {
    set_seakeeping(state_, start_, k_[stage], h);
  }

  // RK4 stage `stage` with the midship point at north_m, east_m: its rates and (but for the
  // last stage) the next stage's state
  void stage(int stage, double north_m, double east_m, double dt_s) {
    if (!moving_) return;
    rates(stage, north_m, east_m);
    if (stage < 3) advance(stage, stage < 2 ? 0.5 * dt_s : dt_s);
  }

  // the step's end into `ship` (which still holds the step's start), and the anchor's place
  // as step() leaves it
  void finish(double dt_s, ShipState& ship) {
    if (!moving_) return;
    set_seakeeping(ship.seakeeping, start_, rk4_sum(k_[0], k_[1], k_[2], k_[3]), dt_s);
    keep_anchor_place(dt_s, ship);
  }

 private:
  const EnvSample& env_;
  const SeakeepingExcitation& waves_;
  const SeakeepingState start_;  // at the step's start
  const double start_north_m_;
  const double start_east_m_;
  SeakeepingState state_;  // the stage state
  double mid_time_s_ = 0.0;
  double end_time_s_ = 0.0;
  bool moving_ = false;
  bool in_waves_ = false;
  WavePhases start_phases_;
  WavePhases stage_phases_;
  SeakeepingState k_[4];  // the stages' rates
};

// N doubles as lanes
template <std::size_t N, std::size_t... I>
[[gnu::always_inline]] inline Lanes<N> values(const std::array<const double*, N>& x,
                                              std::index_sequence<I...>) {
  return Lanes<N>(*x[I]...);
}
// N doubles side by side as lanes
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> load(const double (&x)[N]) {
  Lanes<N> out;
  std::memcpy(&out.raw, x, sizeof(x));
  return out;
}

// The heave, pitch and roll of N ships over a step that the lanes took, from the midship
// points of the lanes' four RK4 stages: in the lanes where all are in waves of as many terms
// (the same sea), else each ship's by LaneSeakeeping. They do not couple into the lanes'
// motion, so they run after it, in a function of their own (step_lanes_seakeeping()): called at
// each stage from within the lanes, they would make the lanes keep their registers in memory
// across the calls, and share their stack frame. `ships` still hold the step's start; their
// heave, pitch and roll (and the anchor's place) come out as step() leaves them.
template <std::size_t N>
[[gnu::always_inline]] inline void lanes_seakeeping(const ShipParams& params,
                                                    const std::array<ShipState*, N>& ships,
                                                    const std::array<const EnvSample*, N>& envs,
                                                    double dt_s,
                                                    const double (&stage_north_m)[4][N],
                                                    const double (&stage_east_m)[4][N]) {
  std::array<const SeakeepingExcitation*, N> waves;
  bool lanes = true;
  for (std::size_t i = 0; i < N; ++i) {
    waves[i] = envs[i]->wave_excitation;
    lanes = lanes && waves[i] != nullptr && waves[i]->count > 0 &&
            waves[i]->count == waves[0]->count;
  }
  if (!lanes) {
    for (std::size_t i = 0; i < N; ++i) {
      LaneSeakeeping one(params, *ships[i], *envs[i], dt_s);
      for (int stage = 0; stage < 4; ++stage) {
        const auto at = static_cast<std::size_t>(stage);
        one.stage(stage, stage_north_m[at][i], stage_east_m[at][i], dt_s);
      }
      one.finish(dt_s, *ships[i]);
    }
    return;
  }
  const detail::LaneExcitations<N> excitation{waves};
  const std::size_t count = waves[0]->count;
  // each ship's phases at the step's start (one sine and cosine per term), then on the lanes
  WavePhases phases_of[N];
  for (std::size_t i = 0; i < N; ++i) {
    wave_phases(*waves[i], ships[i]->north_m, ships[i]->east_m, envs[i]->time_s, phases_of[i]);
  }
  detail::LaneWavePhases<N> start_phases;
  detail::LaneWavePhases<N> stage_phases;
  for (std::size_t t = 0; t < count; ++t) {
    std::array<const double*, N> cos_of;
    std::array<const double*, N> sin_of;
    for (std::size_t i = 0; i < N; ++i) {
      cos_of[i] = &phases_of[i].cos[t];
      sin_of[i] = &phases_of[i].sin[t];
    }
    start_phases.cos[t] = values(cos_of, std::make_index_sequence<N>());
    start_phases.sin[t] = values(sin_of, std::make_index_sequence<N>());
  }
  std::array<const ShipState*, N> starts;
  std::array<const SeakeepingState*, N> motions;
  for (std::size_t i = 0; i < N; ++i) {
    starts[i] = ships[i];
    motions[i] = &ships[i]->seakeeping;
  }
  using LaneMotion = detail::LaneSeakeepingState<Lanes<N>>;
  const LaneMotion start = detail::zip(motions);
  LaneMotion state = start;
  const Lanes<N> start_north_m = detail::gather(starts, &ShipState::north_m);
  const Lanes<N> start_east_m = detail::gather(starts, &ShipState::east_m);
  const Lanes<N> start_time_s = detail::gather(envs, &EnvSample::time_s);
  const Lanes<N> mid_time_s = start_time_s + 0.5 * dt_s;
  const Lanes<N> end_time_s = start_time_s + dt_s;
  LaneMotion k[4];
  for (int stage = 0; stage < 4; ++stage) {
    const auto at = static_cast<std::size_t>(stage);
    const detail::LaneWavePhases<N>* phases = &start_phases;
    if (stage != 0) {
      const Lanes<N> time_s = stage == 3 ? end_time_s : mid_time_s;
      detail::advance_phases(excitation, start_phases.cos, start_phases.sin,
                             load(stage_north_m[at]) - start_north_m,
                             load(stage_east_m[at]) - start_east_m, time_s - start_time_s,
                             stage_phases.cos, stage_phases.sin);
      phases = &stage_phases;
    }
    k[at] = detail::seakeeping_rates_at<Lanes<N>>(excitation, state, phases->cos, phases->sin);
    if (stage < 3) set_seakeeping(state, start, k[at], stage < 2 ? 0.5 * dt_s : dt_s);
  }
  LaneMotion end;
  set_seakeeping(end, start, rk4_sum(k[0], k[1], k[2], k[3]), dt_s);
  for (std::size_t i = 0; i < N; ++i) {
    ships[i]->seakeeping = detail::lane_of(end, i);
    keep_anchor_place(dt_s, *ships[i]);
  }
}

// lanes_seakeeping() of a pair, and of four ships (in four AVX2 lanes, where step_four() runs)
[[gnu::noinline]] void step_lanes_seakeeping(const ShipParams& params,
                                             const std::array<ShipState*, 2>& ships,
                                             const std::array<const EnvSample*, 2>& envs,
                                             double dt_s, const double (&stage_north_m)[4][2],
                                             const double (&stage_east_m)[4][2]) {
  lanes_seakeeping<2>(params, ships, envs, dt_s, stage_north_m, stage_east_m);
}
#if defined(LASTMILE_SIM_FOUR_LANES)
LASTMILE_SIM_AVX2 [[gnu::noinline]] void step_lanes_seakeeping(
    const ShipParams& params, const std::array<ShipState*, 4>& ships,
    const std::array<const EnvSample*, 4>& envs, double dt_s,
    const double (&stage_north_m)[4][4], const double (&stage_east_m)[4][4]) {
  lanes_seakeeping<4>(params, ships, envs, dt_s, stage_north_m, stage_east_m);
}
#endif

// pointers to the elements of `a`
template <class T, std::size_t N>
[[gnu::always_inline]] inline std::array<const T*, N> pointers(const std::array<T, N>& a) {
  std::array<const T*, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = &a[i];
  return out;
}

// copies of the ships' states, made in place
template <std::size_t N, std::size_t... I>
[[gnu::always_inline]] inline std::array<ShipState, N> copies(
    const std::array<ShipState*, N>& ships, std::index_sequence<I...>) {
  return {*ships[I]...};
}

// copies of the StepEnvironments of the first ships' samples, one after the other
template <std::size_t N, std::size_t... I>
[[gnu::always_inline]] inline std::array<detail::StepEnvironment, sizeof...(I)> step_environments(
    const ShipParams& params, const std::array<const EnvSample*, N>& envs,
    std::index_sequence<I...>) {
  // (a braced list is evaluated in order, each element copied before the next call)
  return {detail::step_environment(params, *envs[I])...};
}

// N RK4 step()s of N different ships with the same parameters in the lanes, where every ship
// can be stepped there (lanes_can_step()) and no stage meets what only step() handles: the
// same bits as step() of each. Returns false, with every ship as it was, otherwise.
template <std::size_t N>
[[gnu::always_inline]] inline bool step_lanes(const ShipParams& params,
                                              const std::array<ShipState*, N>& ships,
                                              const std::array<const ShipControls*, N>& controls,
                                              const std::array<const EnvSample*, N>& envs,
                                              double dt_s) {
  std::array<ShipState, N> ends = copies(ships, std::make_index_sequence<N>());
  std::array<const ShipState*, N> starts_of;
  std::array<const ShipState*, N> ends_of;
  for (std::size_t i = 0; i < N; ++i) {
    advance_actuators(params, ends[i], *controls[i], dt_s);
    if (!lanes_can_step(params, *ships[i], ends[i], *controls[i])) return false;
    starts_of[i] = ships[i];
    ends_of[i] = &ends[i];
  }
  // step_environment()'s reference holds until the next call: all but the last one copied
  const std::array<detail::StepEnvironment, N - 1> step_envs =
      step_environments(params, envs, std::make_index_sequence<N - 1>());
  std::array<const detail::StepEnvironment*, N> step_envs_of;
  for (std::size_t i = 0; i < N - 1; ++i) step_envs_of[i] = &step_envs[i];
  step_envs_of[N - 1] = &detail::step_environment(params, *envs[N - 1]);
  const detail::BasicStepEnvironment<Lanes<N>> step_env = detail::zip(step_envs_of);
  const Lanes<N> wind_speed_mps = detail::gather(envs, &EnvSample::wind_speed_mps);
  // heave, pitch and roll move only in waves or while they decay (as in step())
  bool sea_moves = false;
  for (std::size_t i = 0; i < N; ++i) {
    sea_moves = sea_moves || !seakeeping_at_rest(wave_terms(*envs[i]), ships[i]->seakeeping);
  }
  const LaneState<N> start = lane_state(starts_of);
  const LaneState<N> end = lane_state(ends_of);
  // (lane by lane: built from an array of the ships' SinCos instead, step_pair() ran a fifth
  // slower in waves, and step_four() no faster)
  detail::BasicSinCos<Lanes<N>> start_heading;
  for (std::size_t i = 0; i < N; ++i) {
    const SinCos trig = phase_sin_cos(ships[i]->psi_rad);
    start_heading.sin.raw[i] = trig.sin;
    start_heading.cos.raw[i] = trig.cos;
  }
  // the rudder at the stages, as interpolate_rudder_and_shaft() leaves it (at the start, at
  // mid-step for the middle two, at the end): worked out before the stages, one ship at a time
  std::array<detail::RudderAngle, N> angles[3];
  for (std::size_t i = 0; i < N; ++i) {
    const double from = ships[i]->delta_rad;
    const double to = ends[i].delta_rad;
    StageRudder rudder(params, step_envs_of[i]->forces, from);
    angles[0][i] = rudder.at(from);
    angles[1][i] = rudder.at(from + 0.5 * (to - from));
    angles[2][i] = rudder.at(from + 1.0 * (to - from));
  }
  detail::BasicRudderAngle<Lanes<N>> stage_rudders[3];
  for (int at = 0; at < 3; ++at) stage_rudders[at] = detail::zip(pointers(angles[at]));
  const DerivedShipConstants& c = params.derived;
  detail::LaneFallback fallback;
  LaneState<N> state = start;
  // the stages' midship points, for the heave, pitch and roll after the lanes
  double stage_north_m[4][N];
  double stage_east_m[4][N];
  // step()'s derivatives_at() on every lane, for RK4 stage `stage`
  const auto rates = [&](int stage) __attribute__((always_inline)) {
    std::memcpy(stage_north_m[stage], &state.north_m.raw, sizeof(stage_north_m[stage]));
    std::memcpy(stage_east_m[stage], &state.east_m.raw, sizeof(stage_east_m[stage]));
    const detail::BasicSinCos<Lanes<N>> heading =
        detail::rotate(start_heading, state.psi_rad - start.psi_rad);
    const detail::BasicRudderAngle<Lanes<N>>& rudder =
        stage_rudders[stage == 0 ? 0 : stage == 3 ? 2 : 1];
    const detail::BasicStageForces<Lanes<N>> forces = detail::stage_forces(
        params, step_env, wind_speed_mps, state.u_mps, state.v_mps, state.r_radps,
        state.n_rps, state.pitch_ratio, heading.cos, heading.sin, rudder.trig, fallback);
    return detail::motion_rates(c, forces.wrench, forces.lift, rudder, state.u_mps,
                                state.v_mps, state.r_radps, heading.cos, heading.sin,
                                step_env.current_north_mps, step_env.current_east_mps);
  };
  // step()'s RK4, stage by stage
  const detail::BasicMotionRates<Lanes<N>> k1 = rates(0);
  set_motion(state, start, k1, 0.5 * dt_s);
  interpolate_rudder_and_shaft(state, start, end, 0.5);
  const detail::BasicMotionRates<Lanes<N>> k2 = rates(1);
  set_motion(state, start, k2, 0.5 * dt_s);
  const detail::BasicMotionRates<Lanes<N>> k3 = rates(2);
  set_motion(state, start, k3, dt_s);
  interpolate_rudder_and_shaft(state, start, end, 1.0);
  const detail::BasicMotionRates<Lanes<N>> k4 = rates(3);
  if (fallback.taken) return false;
  detail::BasicMotionRates<Lanes<N>> k;
  rk4_motion_sum(k, k1, k2, k3, k4);
  set_motion(state, start, k, dt_s);
  // heave, pitch and roll from the ships' states at the step's start, then the rest
  if (sea_moves) {
    step_lanes_seakeeping(params, ships, envs, dt_s, stage_north_m, stage_east_m);
  }
  // back into the ships' states, as step() leaves them
  for (std::size_t lane = 0; lane < N; ++lane) {
    ShipState* ship = ships[lane];
    ship->north_m = state.north_m[lane];
    ship->east_m = state.east_m[lane];
    ship->psi_rad = core::wrap_two_pi(state.psi_rad[lane]);
    ship->u_mps = state.u_mps[lane];
    ship->v_mps = state.v_mps[lane];
    ship->r_radps = state.r_radps[lane];
    // (the actuators from the step's start, which their fields still hold)
    interpolate_actuators(*ship, *ship, ends[lane], 1.0);
  }
  return true;
}

// step_four()'s lanes: compiled for AVX2 (the four lanes in one register), called only where
// the processor has it. AVX2 without FMA gives the same bits as step(). Only this function is
// compiled for AVX2: what it calls and does not inline is the x86-64 baseline's code, so that
// no AVX2 code can stand in for a baseline function elsewhere (a clone of an inline function
// compiled here is never linked in place of another TU's).
#if defined(LASTMILE_SIM_FOUR_LANES)
LASTMILE_SIM_AVX2 [[gnu::noinline]] bool step_four_lanes(
    const ShipParams& params, const std::array<ShipState*, 4>& ships,
    const std::array<const ShipControls*, 4>& controls,
    const std::array<const EnvSample*, 4>& envs, double dt_s) {
  return step_lanes<4>(params, ships, controls, envs, dt_s);
}
#endif

}  // namespace

bool step_pair(const ShipParams& params, ShipState& a, const ShipControls& controls_a,
               const EnvSample& env_a, ShipState& b, const ShipControls& controls_b,
               const EnvSample& env_b, double dt_s) {
  if (&a != &b &&
      step_lanes<2>(params, {&a, &b}, {&controls_a, &controls_b}, {&env_a, &env_b}, dt_s)) {
    return true;
  }
  // each ship alone (`a` and `b` the same object: two step()s of it in a row)
  step(params, a, controls_a, env_a, dt_s, Integrator::rk4);
  step(params, b, controls_b, env_b, dt_s, Integrator::rk4);
  return false;
}

namespace {

// whether no ship of `ships` is given twice
bool distinct(const std::array<ShipStep, 4>& ships) {
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      if (&ships[i].state == &ships[j].state) return false;
    }
  }
  return true;
}

}  // namespace

namespace detail {

bool four_lanes_available() {
#if defined(LASTMILE_SIM_FOUR_LANES)
  static const bool avx2 = __builtin_cpu_supports("avx2") != 0;
  return avx2;
#else
  return false;
#endif
}

bool step_in_four_lanes([[maybe_unused]] const ShipParams& params,
                        const std::array<ShipStep, 4>& ships, [[maybe_unused]] double dt_s) {
  if (!distinct(ships)) return false;
#if defined(LASTMILE_SIM_FOUR_LANES)
  return four_lanes_available() &&
         step_four_lanes(params,
                         {&ships[0].state, &ships[1].state, &ships[2].state, &ships[3].state},
                         {&ships[0].controls, &ships[1].controls, &ships[2].controls,
                          &ships[3].controls},
                         {&ships[0].env, &ships[1].env, &ships[2].env, &ships[3].env}, dt_s);
#else
  return false;
#endif
}

}  // namespace detail

int step_four(const ShipParams& params, const std::array<ShipStep, 4>& ships, double dt_s) {
  if (detail::step_in_four_lanes(params, ships, dt_s)) return 4;
  // ships 0 and 1, then 2 and 3 (a ship more than once: step()s in order, as step_pair() does
  // for one ship twice, so that every repeat is stepped again)
  if (!distinct(ships)) {
    for (const ShipStep& s : ships) step(params, s.state, s.controls, s.env, dt_s, Integrator::rk4);
    return 0;
  }
  int in_lanes = 0;
  for (std::size_t p = 0; p < 4; p += 2) {
    const ShipStep& a = ships[p];
    const ShipStep& b = ships[p + 1];
    if (step_pair(params, a.state, a.controls, a.env, b.state, b.controls, b.env, dt_s)) {
      in_lanes += 2;
    }
  }
  return in_lanes;
}

}  // namespace lastmile::sim
