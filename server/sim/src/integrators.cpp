#include "lastmile/sim/integrators.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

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

namespace lastmile::sim {

namespace {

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
  const std::size_t wave_terms = waves != nullptr ? waves->count : 0;
  const bool seakeeping = !seakeeping_at_rest(wave_terms, start.seakeeping);
  const bool extras = seakeeping || start.anchor_deployed;
  StageRudder rudder(params, step_env.forces, state.delta_rad);
  // wave phases: those of the step's start, moved on to each later stage's place and time by
  // angle addition (one sine and cosine per wave component and step)
  const bool in_waves = wave_terms > 0;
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

using detail::Lanes2;

// Two ships' continuous state and actuator positions, one per lane (the part of step()'s stage
// state that the lanes carry: no anchor, no heave, pitch and roll)
struct PairState {
  Lanes2 north_m, east_m, psi_rad, u_mps, v_mps, r_radps;
  Lanes2 delta_rad, n_rps, pitch_ratio;
};

PairState pair_state(const ShipState& a, const ShipState& b) {
  return {{a.north_m, b.north_m},     {a.east_m, b.east_m},   {a.psi_rad, b.psi_rad},
          {a.u_mps, b.u_mps},         {a.v_mps, b.v_mps},     {a.r_radps, b.r_radps},
          {a.delta_rad, b.delta_rad}, {a.n_rps, b.n_rps},     {a.pitch_ratio, b.pitch_ratio}};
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

// The heave, pitch and roll of one ship of a pair, stepped after the lanes by step()'s scalar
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
        start_east_m_(start.east_m),
        anchor_north_m_(start.anchor_north_m),
        anchor_east_m_(start.anchor_east_m) {
    const std::size_t wave_terms = env.wave_excitation != nullptr ? env.wave_excitation->count : 0;
    moving_ = !seakeeping_at_rest(wave_terms, start.seakeeping);
    in_waves_ = wave_terms > 0;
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

  // the step's end into `ship`, and the anchor's place as step() leaves it
  void finish(double dt_s, ShipState& ship) {
    if (!moving_) return;
    set_seakeeping(ship.seakeeping, start_, rk4_sum(k_[0], k_[1], k_[2], k_[3]), dt_s);
    finish_anchor(dt_s, ship);
  }

  // the anchor's place moved on by dt_s times its zero rates, as step() does
  void finish_anchor(double dt_s, ShipState& ship) const {
    const double still = dt_s * rk4_weighted(0.0, 0.0, 0.0, 0.0);
    ship.anchor_north_m = anchor_north_m_ + still;
    ship.anchor_east_m = anchor_east_m_ + still;
  }

 private:
  const EnvSample& env_;
  const SeakeepingExcitation& waves_;
  const SeakeepingState start_;  // at the step's start
  friend class PairSeakeeping;
  const double start_north_m_;
  const double start_east_m_;
  const double anchor_north_m_;
  const double anchor_east_m_;
  SeakeepingState state_;  // the stage state
  double mid_time_s_ = 0.0;
  double end_time_s_ = 0.0;
  bool moving_ = false;
  bool in_waves_ = false;
  WavePhases start_phases_;
  WavePhases stage_phases_;
  SeakeepingState k_[4];  // the stages' rates
};

// The heave, pitch and roll of both ships of a pair: in the lanes where both are in waves of
// as many terms (the same sea), else each ship's by LaneSeakeeping. Their rates at each stage
// do not feed back into the lanes' motion, so they run beside it.
class PairSeakeeping {
 public:
  PairSeakeeping(const ShipParams& params, const ShipState& a, const EnvSample& env_a,
                 const ShipState& b, const EnvSample& env_b, double dt_s)
      : a_(params, a, env_a, dt_s), b_(params, b, env_b, dt_s) {
    lanes_ = a_.moving_ && b_.moving_ && a_.in_waves_ && b_.in_waves_ &&
             env_a.wave_excitation->count == env_b.wave_excitation->count;
    if (!lanes_) return;
    const std::size_t count = env_a.wave_excitation->count;
    for (std::size_t i = 0; i < count; ++i) {
      start_phases_.cos[i] = {a_.start_phases_.cos[i], b_.start_phases_.cos[i]};
      start_phases_.sin[i] = {a_.start_phases_.sin[i], b_.start_phases_.sin[i]};
    }
    start_ = detail::zip(a_.start_, b_.start_);
    state_ = start_;
    start_north_m_ = {a_.start_north_m_, b_.start_north_m_};
    start_east_m_ = {a_.start_east_m_, b_.start_east_m_};
    start_time_s_ = {env_a.time_s, env_b.time_s};
    mid_time_s_ = start_time_s_ + 0.5 * dt_s;
    end_time_s_ = start_time_s_ + dt_s;
  }

  // RK4 stage `stage` (0 to 3) with the midship points at north_m, east_m: its rates and (but
  // for the last stage) the next stage's state
  [[gnu::always_inline]] void stage(int stage, Lanes2 north_m, Lanes2 east_m, double dt_s) {
    if (!lanes_) {
      a_.stage(stage, north_m[0], east_m[0], dt_s);
      b_.stage(stage, north_m[1], east_m[1], dt_s);
      return;
    }
    const detail::TwoExcitations waves{a_.waves_, b_.waves_};
    const detail::LaneWavePhases* phases = &start_phases_;
    if (stage != 0) {
      const Lanes2 time_s = stage == 3 ? end_time_s_ : mid_time_s_;
      detail::advance_phases(waves, start_phases_.cos, start_phases_.sin,
                             north_m - start_north_m_, east_m - start_east_m_,
                             time_s - start_time_s_, stage_phases_.cos, stage_phases_.sin);
      phases = &stage_phases_;
    }
    k_[stage] = detail::seakeeping_rates_at<Lanes2>(waves, state_, phases->cos, phases->sin);
    if (stage < 3) set_seakeeping(state_, start_, k_[stage], stage < 2 ? 0.5 * dt_s : dt_s);
  }

  // the step's end into ships a and b, as step() leaves them
  void finish(double dt_s, ShipState& a, ShipState& b) {
    if (!lanes_) {
      a_.finish(dt_s, a);
      b_.finish(dt_s, b);
      return;
    }
    detail::LaneSeakeepingState end;
    set_seakeeping(end, start_, rk4_sum(k_[0], k_[1], k_[2], k_[3]), dt_s);
    a.seakeeping = detail::lane_of(end, 0);
    b.seakeeping = detail::lane_of(end, 1);
    a_.finish_anchor(dt_s, a);
    b_.finish_anchor(dt_s, b);
  }

 private:
  LaneSeakeeping a_;
  LaneSeakeeping b_;
  bool lanes_ = false;
  detail::LaneSeakeepingState start_;
  detail::LaneSeakeepingState state_;
  Lanes2 start_north_m_;
  Lanes2 start_east_m_;
  Lanes2 start_time_s_;
  Lanes2 mid_time_s_;
  Lanes2 end_time_s_;
  detail::LaneWavePhases start_phases_;
  detail::LaneWavePhases stage_phases_;
  detail::LaneSeakeepingState k_[4];
};

}  // namespace

bool step_pair(const ShipParams& params, ShipState& a, const ShipControls& controls_a,
               const EnvSample& env_a, ShipState& b, const ShipControls& controls_b,
               const EnvSample& env_b, double dt_s) {
  if (&a == &b) {
    // one ship twice: two steps in a row
    step(params, a, controls_a, env_a, dt_s, Integrator::rk4);
    step(params, b, controls_b, env_b, dt_s, Integrator::rk4);
    return false;
  }
  ShipState end_a = a;
  ShipState end_b = b;
  advance_actuators(params, end_a, controls_a, dt_s);
  advance_actuators(params, end_b, controls_b, dt_s);
  const auto each_alone = [&] {
    step(params, a, controls_a, env_a, dt_s, Integrator::rk4);
    step(params, b, controls_b, env_b, dt_s, Integrator::rk4);
    return false;
  };
  if (!lanes_can_step(params, a, end_a, controls_a) ||
      !lanes_can_step(params, b, end_b, controls_b)) {
    return each_alone();
  }
  // step_environment() keeps one ship's worth per parameters: the first one copied
  const detail::StepEnvironment step_env_a = detail::step_environment(params, env_a);
  const detail::StepEnvironment& step_env_b = detail::step_environment(params, env_b);
  const detail::BasicStepEnvironment<Lanes2> step_env = detail::zip(step_env_a, step_env_b);
  const Lanes2 wind_speed_mps(env_a.wind_speed_mps, env_b.wind_speed_mps);
  const PairState start = pair_state(a, b);
  const PairState end = pair_state(end_a, end_b);
  const SinCos trig_a = phase_sin_cos(a.psi_rad);
  const SinCos trig_b = phase_sin_cos(b.psi_rad);
  const detail::BasicSinCos<Lanes2> start_heading{{trig_a.sin, trig_b.sin},
                                                  {trig_a.cos, trig_b.cos}};
  StageRudder rudder_a(params, step_env_a.forces, a.delta_rad);
  StageRudder rudder_b(params, step_env_b.forces, b.delta_rad);
  const DerivedShipConstants& c = params.derived;
  detail::LaneFallback fallback;
  PairState state = start;
  // heave, pitch and roll: the two ships' stages beside the lanes'
  PairSeakeeping sea(params, a, env_a, b, env_b, dt_s);
  // step()'s derivatives_at() on both lanes, for RK4 stage `stage`
  const auto rates = [&](int stage) __attribute__((always_inline)) {
    sea.stage(stage, state.north_m, state.east_m, dt_s);
    const detail::BasicSinCos<Lanes2> heading =
        detail::rotate(start_heading, state.psi_rad - start.psi_rad);
    const detail::BasicRudderAngle<Lanes2> rudder =
        detail::zip(rudder_a.at(state.delta_rad[0]), rudder_b.at(state.delta_rad[1]));
    const detail::BasicStageForces<Lanes2> forces = detail::stage_forces(
        params, step_env, wind_speed_mps, state.u_mps, state.v_mps, state.r_radps,
        state.n_rps, state.pitch_ratio, heading.cos, heading.sin, rudder.trig, fallback);
    return detail::motion_rates(c, forces.wrench, forces.lift, rudder, state.u_mps,
                                state.v_mps, state.r_radps, heading.cos, heading.sin,
                                step_env.current_north_mps, step_env.current_east_mps);
  };
  // step()'s RK4, stage by stage
  const detail::BasicMotionRates<Lanes2> k1 = rates(0);
  set_motion(state, start, k1, 0.5 * dt_s);
  interpolate_rudder_and_shaft(state, start, end, 0.5);
  const detail::BasicMotionRates<Lanes2> k2 = rates(1);
  set_motion(state, start, k2, 0.5 * dt_s);
  const detail::BasicMotionRates<Lanes2> k3 = rates(2);
  set_motion(state, start, k3, dt_s);
  interpolate_rudder_and_shaft(state, start, end, 1.0);
  const detail::BasicMotionRates<Lanes2> k4 = rates(3);
  if (fallback.taken) return each_alone();
  detail::BasicMotionRates<Lanes2> k;
  rk4_motion_sum(k, k1, k2, k3, k4);
  set_motion(state, start, k, dt_s);
  // back into the ships' states, as step() leaves them
  int lane = 0;
  for (ShipState* ship : {&a, &b}) {
    const ShipState& ship_end = lane == 0 ? end_a : end_b;
    const ShipState ship_start = *ship;
    ship->north_m = state.north_m[lane];
    ship->east_m = state.east_m[lane];
    ship->psi_rad = core::wrap_two_pi(state.psi_rad[lane]);
    ship->u_mps = state.u_mps[lane];
    ship->v_mps = state.v_mps[lane];
    ship->r_radps = state.r_radps[lane];
    interpolate_actuators(*ship, ship_start, ship_end, 1.0);
    ++lane;
  }
  sea.finish(dt_s, a, b);
  return true;
}

}  // namespace lastmile::sim
