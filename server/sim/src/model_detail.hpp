#pragma once
/// \file model_detail.hpp
/// Internal pieces shared by the force functions and derivatives(): the per-step environment,
/// the wind with a known heading, and the anchor pull (the inline force kernels come with it).

#include <array>
#include <cmath>

#include "force_kernels.hpp"
#include "lastmile/sim/integrators.hpp"
#include "lastmile/sim/ship_model.hpp"
#include "lastmile/sim/ship_params.hpp"
#include "lastmile/sim/seakeeping.hpp"
#include "lastmile/sim/ship_state.hpp"

namespace lastmile::sim::detail {

/// Blendermann wind coefficients for one air density (see wind_force()).
template <class T>
struct BasicWindConstants {
  T X_kgpm = 0.0;         ///< 0.5 rho_air CD_l A_F [kg/m]
  T Y_kgpm = 0.0;         ///< 0.5 rho_air CD_t A_L [kg/m]
  T cross = 0.0;          ///< 2 delta (1 - CD_l / CD_t): D V^4 = V^4 - cross x^2 y^2 [-]
  T centroid_m = 0.0;     ///< s_L [m]
  T lever_shift_m = 0.0;  ///< 0.09 L_oa [m]
};
using WindConstants = BasicWindConstants<double>;

/// N ships' WindConstants, ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]] inline BasicWindConstants<Lanes<N>> zip(
    const std::array<const WindConstants*, N>& s) {
  using W = WindConstants;
  return {gather(s, &W::X_kgpm), gather(s, &W::Y_kgpm), gather(s, &W::cross),
          gather(s, &W::centroid_m), gather(s, &W::lever_shift_m)};
}

/// The WindConstants of a ship at air density `air_density_kgpm3`.
WindConstants wind_constants(const WindParams& wind, double air_density_kgpm3);

/// Anchor chain pull and the dragging velocity of the anchor (frame N) when the pull exceeds
/// the holding force.
struct AnchorPull {
  Wrench wrench;                  ///< chain force on the ship, body frame, about midship
  double drag_north_mps = 0.0;    ///< anchor velocity over the bottom, north [m/s]
  double drag_east_mps = 0.0;     ///< anchor velocity over the bottom, east [m/s]
};

/// What derivatives() needs from the environment and the ship that does not change with the
/// state: computed once per step by the integrator (the environment sample is the same for all
/// stages of a step, only its time moves), once per call by derivatives(). Per lane for the lanes
/// (ships with the same parameters: the flags are the parameters').
template <class T>
struct BasicStepEnvironment {
  BasicForceConstants<T> forces;        ///< hull, propeller and rudder constants at depth, density
  BasicWindConstants<T> wind_constants; ///< wind coefficients at the sample's air density
  T current_north_mps = 0.0;            ///< current over ground, north [m/s]
  T current_east_mps = 0.0;             ///< current over ground, east [m/s]
  T wind_cos_from = 1.0;                ///< cos of the true wind direction (from) [-]
  T wind_sin_from = 0.0;                ///< sin of the true wind direction (from) [-]
  bool wind = false;                    ///< the ship has wind areas (else no wind force at all)
  bool thrusters = false;               ///< a tunnel thruster is fitted
};
using StepEnvironment = BasicStepEnvironment<double>;

/// N ships' StepEnvironments (of the same parameters), ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]] inline BasicStepEnvironment<Lanes<N>> zip(
    const std::array<const StepEnvironment*, N>& s) {
  using E = StepEnvironment;
  return {zip(members(s, &E::forces)),
          zip(members(s, &E::wind_constants)),
          gather(s, &E::current_north_mps),
          gather(s, &E::current_east_mps),
          gather(s, &E::wind_cos_from),
          gather(s, &E::wind_sin_from),
          s[0]->wind,
          s[0]->thrusters};
}

/// The state-independent part of the environment for derivatives_with_heading(). The last
/// ones computed on this thread are kept, several ships' worth. Each keeps the exact inputs it
/// came from: the parameters' object and revision, and the sample's depth, densities and wind
/// direction, and whether the wind blows. Gusts (the wind's speed) and the current (set on
/// every call) do not make it compute afresh. The reference holds until the next call on this
/// thread.
const StepEnvironment& step_environment(const ShipParams& params, const EnvSample& env);

/// Below this relative wind speed [m/s] the wind force is zero.
inline constexpr double kCalmAir_mps = 1e-9;

/// Blendermann wind wrench for the apparent wind velocity (towards) air_x, air_y in frame B.
/// With V the apparent wind speed and gamma its angle off the bow, cos(gamma) = -air_x / V and
/// sin(gamma) = -air_y / V, so X = X_kgpm air_x V / D, Y = Y_kgpm air_y V / D with
/// D = 1 - cross air_x^2 air_y^2 / V^4: one square root and one division, no angle.
/// For double or the lanes (the lanes leave calm air to the scalar code).
template <class T, class F>
[[gnu::always_inline]]
inline WrenchOf<T> wind_from_air(const BasicWindConstants<T>& w, T air_x, T air_y, F& fallback) {
  const T V2 = air_x * air_x + air_y * air_y;
  if (rare(V2 < kCalmAir_mps * kCalmAir_mps, fallback)) return {};
  const T V = sqrt_of(V2);
  // E = D V^4; with inv = 1 / (V E): V / D = V^6 inv and 1 / V = E inv
  const T E = V2 * V2 - w.cross * (air_x * air_x) * (air_y * air_y);
  const T inv = 1.0 / (V * E);
  const T V_over_D = V2 * V2 * V2 * inv;
  const T X = w.X_kgpm * air_x * V_over_D;
  const T Y = w.Y_kgpm * air_y * V_over_D;
  // the centre of effort moves aft from head to stern wind: s_L + 0.09 L_oa cos(gamma)
  const T lever = w.centroid_m - w.lever_shift_m * air_x * E * inv;
  return {X, Y, Y * lever};
}

/// wind_from_air() of one ship.
[[gnu::always_inline]]
inline Wrench wind_from_air(const WindConstants& w, double air_x, double air_y) {
  NoFallback scalar;
  return wind_from_air(w, air_x, air_y, scalar);
}

/// wind_force() with the heading's cosine and sine already known (the true wind direction
/// relative to the bow by angle addition instead of libm), for the true wind speed
/// `wind_speed_mps` of the sample (of each lane's).
template <class T, class F>
[[gnu::always_inline]]
inline WrenchOf<T> wind_force_with_heading(const BasicStepEnvironment<T>& step_env,
                                           T wind_speed_mps, T cos_psi, T sin_psi,
                                           T u_ground_mps, T v_ground_mps, F& fallback) {
  if (!step_env.wind) return {};
  T air_x = -u_ground_mps;
  T air_y = -v_ground_mps;
  // the true wind added to the apparent wind of the own motion
  const auto add_true_wind = [&](T& x, T& y) __attribute__((always_inline)) {
    // cos and sin of (wind_from - psi) by angle addition
    const T cos_rel = step_env.wind_cos_from * cos_psi + step_env.wind_sin_from * sin_psi;
    const T sin_rel = step_env.wind_sin_from * cos_psi - step_env.wind_cos_from * sin_psi;
    x -= wind_speed_mps * cos_rel;
    y -= wind_speed_mps * sin_rel;
  };
  if constexpr (kLanes<T>) {
    const auto blowing = wind_speed_mps != 0.0;
    if (any(blowing)) {
      T x = air_x;
      T y = air_y;
      add_true_wind(x, y);
      air_x = select(blowing, x, air_x);
      air_y = select(blowing, y, air_y);
    }
  } else {
    if (wind_speed_mps != 0.0) add_true_wind(air_x, air_y);
  }
  return wind_from_air(step_env.wind_constants, air_x, air_y, fallback);
}

/// Chain pull at heading cos/sin already computed.
AnchorPull anchor_pull(const ShipParams& params, const ShipState& state, double depth_m,
                       double cos_psi, double sin_psi);

/// seakeeping_derivatives() of the state: at `phases`, those of its place and time, where given
/// (the integrator's stages in waves), else from its place and time.
[[gnu::always_inline]]
inline SeakeepingState seakeeping_rates(const SeakeepingExcitation& waves,
                                        const ShipState& state, double time_s,
                                        const WavePhases* phases) {
  if (phases != nullptr) return seakeeping_derivatives(waves, state.seakeeping, *phases);
  return seakeeping_derivatives(waves, state.seakeeping, state.north_m, state.east_m, time_s);
}

/// The accelerations (du/dt, dv/dt, dr/dt in the fields X, Y, N) that the wrench f gives the
/// hull with its added masses and x_G (MMG standard eq. 4 without the velocity terms).
template <class W>
[[gnu::always_inline]]
inline W accelerations(const DerivedShipConstants& c, const W& f) {
  return {f.X_N * c.inv_m_plus_m_x_kg,
          (c.izz_total_kgm2 * f.Y_N - c.m_x_G_kgm * f.N_Nm) * c.inv_sway_yaw_det,
          (c.m_plus_m_y_kg * f.N_Nm - c.m_x_G_kgm * f.Y_N) * c.inv_sway_yaw_det};
}

/// A rudder angle as the stages use it: its sin_cos_rudder() and the accelerations() of its
/// rudder_wrench_per_lift() (what one unit of rudder_lift() adds to du/dt, dv/dt, dr/dt).
template <class T>
struct BasicRudderAngle {
  BasicSinCos<T> trig;         ///< sine and cosine of the angle
  WrenchOf<T> accel_per_lift;  ///< accelerations per unit of rudder_lift() [m/s^2, m/s^2, rad/s^2 per m^2/s^2]
};
using RudderAngle = BasicRudderAngle<double>;

/// N ships' RudderAngles, ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]]
inline BasicRudderAngle<Lanes<N>> zip(const std::array<const RudderAngle*, N>& s) {
  const std::array<const SinCos*, N> trig = members(s, &RudderAngle::trig);
  const std::array<const Wrench*, N> accel = members(s, &RudderAngle::accel_per_lift);
  return {{gather(trig, &SinCos::sin), gather(trig, &SinCos::cos)},
          {gather(accel, &Wrench::X_N), gather(accel, &Wrench::Y_N),
           gather(accel, &Wrench::N_Nm)}};
}

/// The RudderAngle of delta_rad for a ship with the step's force constants.
inline RudderAngle rudder_angle(const ShipParams& params, const ForceConstants& c,
                                double delta_rad) {
  const SinCos trig = sin_cos_rudder(delta_rad);
  return {trig, accelerations(params.derived, rudder_wrench_per_lift(c, trig))};
}

/// The forces of a stage that every ship has: hull, propeller and wind (without the rudder's,
/// which enters the rates through its lift), for the through-water motion u, v, r and the
/// shaft; for double or the lanes.
template <class T>
struct BasicStageForces {
  WrenchOf<T> wrench;  ///< hull, propeller and wind, body frame, about midship
  T lift = 0.0;        ///< rudder_lift() [m^2/s^2]
};

/// The BasicStageForces at heading cos_psi, sin_psi (and the rudder angle's sine and cosine) of
/// a ship with the step environment `step_env` and the true wind speed `wind_speed_mps`.
template <class T, class F>
[[gnu::always_inline]]
inline BasicStageForces<T> stage_forces(const ShipParams& params,
                                        const BasicStepEnvironment<T>& step_env,
                                        T wind_speed_mps, T u, T v, T r, T n_rps, T pitch_ratio,
                                        T cos_psi, T sin_psi, const BasicSinCos<T>& rudder_trig,
                                        F& fallback) {
  // hydrodynamic forces on the through-water motion
  const BasicForceConstants<T>& k = step_env.forces;
  const BasicPropellerInflow<T> inflow = propeller_inflow(params, u, v, r, fallback);
  const BasicThrustPolynomial<T> shaft =
      thrust_polynomial(params.propeller, n_rps, pitch_ratio, fallback);
  const T thrust = thrust_from_inflow(params, k, inflow.u_P_mps, shaft);
  BasicStageForces<T> out;
  out.lift = rudder_lift(params, inflow, rudder_trig, thrust,
                         jet_speed_squared(params, k, u, inflow.wake_factor, shaft));
  out.wrench = hull_wrench(params, k.hull, u, v, r, inflow.speed_mps, inflow.inv_speed_spm,
                           fallback) +
               propeller_wrench(params, thrust);
  if (step_env.wind) {
    // the wind on the motion over ground: through the water plus the current, in B
    const T current_u =
        cos_psi * step_env.current_north_mps + sin_psi * step_env.current_east_mps;
    const T current_v =
        -sin_psi * step_env.current_north_mps + cos_psi * step_env.current_east_mps;
    out.wrench = out.wrench + wind_force_with_heading(step_env, wind_speed_mps, cos_psi, sin_psi,
                                                      u + current_u, v + current_v, fallback);
  }
  return out;
}

/// The rates of the pose and the through-water velocities; for double or the lanes.
template <class T>
struct BasicMotionRates {
  T north_mps = 0.0;   ///< over ground [m/s]
  T east_mps = 0.0;    ///< over ground [m/s]
  T psi_radps = 0.0;   ///< [rad/s]
  T u_mps2 = 0.0;      ///< [m/s^2]
  T v_mps2 = 0.0;      ///< [m/s^2]
  T r_radps2 = 0.0;    ///< [rad/s^2]
};

/// MMG standard eq. 4 about midship, with the x_G coupling, for the wrench f of every force but
/// the rudder's, and the kinematics over ground (the current `current_n`, `current_e`, frame N).
/// Linear in the forces, so the rudder's, the last force of a stage to be known, enters through
/// its own accelerations per unit lift.
template <class T>
[[gnu::always_inline]]
inline BasicMotionRates<T> motion_rates(const DerivedShipConstants& c, const WrenchOf<T>& f,
                                        T lift, const BasicRudderAngle<T>& rudder, T u, T v,
                                        T r, T cos_psi, T sin_psi, T current_n, T current_e) {
  const WrenchOf<T> inertial{c.m_plus_m_y_kg * v * r + c.m_x_G_kgm * r * r,
                             -c.m_plus_m_x_kg * u * r, -c.m_x_G_kgm * u * r};
  const WrenchOf<T> a = accelerations(c, f + inertial);
  const WrenchOf<T>& a_rudder = rudder.accel_per_lift;
  BasicMotionRates<T> dot;
  dot.u_mps2 = a.X_N + lift * a_rudder.X_N;
  dot.v_mps2 = a.Y_N + lift * a_rudder.Y_N;
  dot.r_radps2 = a.N_Nm + lift * a_rudder.N_Nm;
  // kinematics over ground
  dot.north_mps = cos_psi * u - sin_psi * v + current_n;
  dot.east_mps = sin_psi * u + cos_psi * v + current_e;
  dot.psi_radps = r;
  return dot;
}

/// derivatives() with the heading's cosine and sine, sin_cos_rudder() of the rudder angle and
/// the step environment already known (the integrator rotates the heading from the step's start
/// instead of calling libm at every stage, and reuses the rudder's where the angle repeats).
/// `seakeeping`: heave, pitch and roll may move (false only where the caller knows that there
/// are no waves and the ship is at rest in them, so that every rate is zero); `wave_phases`:
/// those of the wave excitation's terms at the state's place and time, or nullptr (computed
/// here). Always inline: the integrator compiles its stages into one body with it.
[[gnu::always_inline]]
inline StateDot derivatives_with_heading(const ShipParams& params, const ShipState& state,
                                         const ShipControls& controls, const EnvSample& env,
                                         const StepEnvironment& step_env, bool seakeeping,
                                         const WavePhases* wave_phases, double cos_psi,
                                         double sin_psi, const RudderAngle& rudder) {
  const double u = state.u_mps;
  NoFallback scalar;
  const BasicStageForces<double> forces =
      stage_forces(params, step_env, env.wind_speed_mps, u, state.v_mps, state.r_radps,
                   state.n_rps, state.pitch_ratio, cos_psi, sin_psi, rudder.trig, scalar);
  Wrench f = forces.wrench;
  // everything else, skipped cheaply where the ship or the controls have none of it
  if (step_env.thrusters && (state.bow_thrust_ratio != 0.0 || state.stern_thrust_ratio != 0.0)) {
    f = f + thruster_force(params, u, state.bow_thrust_ratio, state.stern_thrust_ratio);
  }
  if (controls.point_force_count > 0) f = f + point_forces_wrench(controls);
  AnchorPull anchor;
  if (state.anchor_deployed) {
    anchor = anchor_pull(params, state, env.depth_m, cos_psi, sin_psi);
    f = f + anchor.wrench;
  }
  const DerivedShipConstants& c = params.derived;
  const BasicMotionRates<double> m =
      motion_rates(c, f, forces.lift, rudder, u, state.v_mps, state.r_radps, cos_psi, sin_psi,
                   step_env.current_north_mps, step_env.current_east_mps);
  StateDot dot;
  dot.u_mps2 = m.u_mps2;
  dot.v_mps2 = m.v_mps2;
  dot.r_radps2 = m.r_radps2;
  dot.north_mps = m.north_mps;
  dot.east_mps = m.east_mps;
  dot.psi_radps = m.psi_radps;
  dot.anchor_north_mps = anchor.drag_north_mps;
  dot.anchor_east_mps = anchor.drag_east_mps;
  // heave, pitch and roll (uncoupled oscillators of seakeeping.hpp)
  const SeakeepingExcitation& waves =
      env.wave_excitation != nullptr ? *env.wave_excitation : c.calm_excitation;
  if (seakeeping) dot.seakeeping = seakeeping_rates(waves, state, env.time_s, wave_phases);
  return dot;
}

/// Whether step_four() runs its four lanes on this processor (GCC on x86-64 with AVX2), for the
/// tests and the benchmark to say which code they ran.
bool four_lanes_available();

/// step_four()'s four lanes alone: true where they stepped the four ships (four different ships
/// that the lanes can step, on a processor with AVX2); false, with every ship as it was,
/// otherwise.
bool step_in_four_lanes(const ShipParams& params, const std::array<ShipStep, 4>& ships,
                        double dt_s);

/// step() as compiled for the x86-64 baseline (SSE2), whatever the processor: the code that
/// step() runs where there is no AVX2 (integrators.cpp), for the tests that check that both give
/// the same bits.
void step_baseline(const ShipParams& params, ShipState& state, const ShipControls& controls,
                   const EnvSample& env, double dt_s, Integrator integrator);

}  // namespace lastmile::sim::detail
