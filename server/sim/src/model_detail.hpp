#pragma once
/// \file model_detail.hpp
/// Internal pieces shared by the force functions and derivatives(): the per-step environment,
/// the wind with a known heading, and the anchor pull (the inline force kernels come with it).

#include <cmath>

#include "force_kernels.hpp"
#include "lastmile/sim/ship_model.hpp"
#include "lastmile/sim/ship_params.hpp"
#include "lastmile/sim/seakeeping.hpp"
#include "lastmile/sim/ship_state.hpp"

namespace lastmile::sim::detail {

/// Blendermann wind coefficients for one air density (see wind_force()).
struct WindConstants {
  double X_kgpm = 0.0;        ///< 0.5 rho_air CD_l A_F [kg/m]
  double Y_kgpm = 0.0;        ///< 0.5 rho_air CD_t A_L [kg/m]
  double cross = 0.0;         ///< 2 delta (1 - CD_l / CD_t): D V^4 = V^4 - cross x^2 y^2 [-]
  double centroid_m = 0.0;    ///< s_L [m]
  double lever_shift_m = 0.0; ///< 0.09 L_oa [m]
};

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
/// stages of a step, only its time moves), once per call by derivatives().
struct StepEnvironment {
  ShallowWaterFactors shallow;     ///< shallow_water_factors() at the sample's depth
  ForceConstants forces;           ///< hull, propeller and rudder constants at depth and density
  WindConstants wind_constants;    ///< wind coefficients at the sample's air density
  double current_north_mps = 0.0;  ///< current over ground, north [m/s]
  double current_east_mps = 0.0;   ///< current over ground, east [m/s]
  double wind_cos_from = 1.0;      ///< cos of the true wind direction (from) [-]
  double wind_sin_from = 0.0;      ///< sin of the true wind direction (from) [-]
  bool wind = false;               ///< the ship has wind areas (else no wind force at all)
  bool thrusters = false;          ///< a tunnel thruster is fitted
};

/// The state-independent part of the environment for derivatives_with_heading(). The last
/// ones computed on this thread are kept (several ships' worth, each with the exact inputs it
/// came from: the parameters' object and revision, the sample but for its time and waves), so
/// the reference holds until the next call on this thread.
const StepEnvironment& step_environment(const ShipParams& params, const EnvSample& env);

/// Below this relative wind speed [m/s] the wind force is zero.
inline constexpr double kCalmAir_mps = 1e-9;

/// Blendermann wind wrench for the apparent wind velocity (towards) air_x, air_y in frame B.
/// With V the apparent wind speed and gamma its angle off the bow, cos(gamma) = -air_x / V and
/// sin(gamma) = -air_y / V, so X = X_kgpm air_x V / D, Y = Y_kgpm air_y V / D with
/// D = 1 - cross air_x^2 air_y^2 / V^4: one square root and one division, no angle.
[[gnu::always_inline]]
inline Wrench wind_from_air(const WindConstants& w, double air_x, double air_y) {
  const double V2 = air_x * air_x + air_y * air_y;
  if (V2 < kCalmAir_mps * kCalmAir_mps) return {};
  const double V = std::sqrt(V2);
  // E = D V^4; with inv = 1 / (V E): V / D = V^6 inv and 1 / V = E inv
  const double E = V2 * V2 - w.cross * (air_x * air_x) * (air_y * air_y);
  const double inv = 1.0 / (V * E);
  const double V_over_D = V2 * V2 * V2 * inv;
  const double X = w.X_kgpm * air_x * V_over_D;
  const double Y = w.Y_kgpm * air_y * V_over_D;
  // the centre of effort moves aft from head to stern wind: s_L + 0.09 L_oa cos(gamma)
  const double lever = w.centroid_m - w.lever_shift_m * air_x * E * inv;
  return {X, Y, Y * lever};
}

/// wind_force() with the heading's cosine and sine already known (the true wind direction
/// relative to the bow by angle addition instead of libm).
[[gnu::always_inline]]
inline Wrench wind_force_with_heading(const EnvSample& env, const StepEnvironment& step_env,
                                      double cos_psi, double sin_psi, double u_ground_mps,
                                      double v_ground_mps) {
  if (!step_env.wind) return {};
  double air_x = -u_ground_mps;
  double air_y = -v_ground_mps;
  if (env.wind_speed_mps != 0.0) {
    // cos and sin of (wind_from - psi) by angle addition
    const double cos_rel = step_env.wind_cos_from * cos_psi + step_env.wind_sin_from * sin_psi;
    const double sin_rel = step_env.wind_sin_from * cos_psi - step_env.wind_cos_from * sin_psi;
    air_x -= env.wind_speed_mps * cos_rel;
    air_y -= env.wind_speed_mps * sin_rel;
  }
  return wind_from_air(step_env.wind_constants, air_x, air_y);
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
[[gnu::always_inline]]
inline Wrench accelerations(const DerivedShipConstants& c, const Wrench& f) {
  return {f.X_N * c.inv_m_plus_m_x_kg,
          (c.izz_total_kgm2 * f.Y_N - c.m_x_G_kgm * f.N_Nm) * c.inv_sway_yaw_det,
          (c.m_plus_m_y_kg * f.N_Nm - c.m_x_G_kgm * f.Y_N) * c.inv_sway_yaw_det};
}

/// A rudder angle as the stages use it: its sin_cos_rudder() and the accelerations() of its
/// rudder_wrench_per_lift() (what one unit of rudder_lift() adds to du/dt, dv/dt, dr/dt).
struct RudderAngle {
  SinCos trig;            ///< sine and cosine of the angle
  Wrench accel_per_lift;  ///< accelerations per unit of rudder_lift() [m/s^2, m/s^2, rad/s^2 per m^2/s^2]
};

/// The RudderAngle of delta_rad for a ship with the step's force constants.
inline RudderAngle rudder_angle(const ShipParams& params, const ForceConstants& c,
                                double delta_rad) {
  const SinCos trig = sin_cos_rudder(delta_rad);
  return {trig, accelerations(params.derived, rudder_wrench_per_lift(c, trig))};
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
  const double v = state.v_mps;
  const double r = state.r_radps;
  // current over ground, in N and in B
  const double current_n = step_env.current_north_mps;
  const double current_e = step_env.current_east_mps;
  const double current_u = cos_psi * current_n + sin_psi * current_e;
  const double current_v = -sin_psi * current_n + cos_psi * current_e;

  // hydrodynamic forces on the through-water motion
  const ForceConstants& k = step_env.forces;
  const PropellerInflow inflow = propeller_inflow(params, u, v, r);
  const ThrustPolynomial shaft = thrust_polynomial(params.propeller, state.n_rps,
                                                   state.pitch_ratio);
  const double thrust = thrust_from_inflow(params, k, inflow.u_P_mps, shaft);
  const double lift = rudder_lift(params, inflow, rudder.trig, thrust,
                                  jet_speed_squared(params, k, u, inflow.wake_factor, shaft));
  Wrench f = hull_wrench(params, k.hull, u, v, r, inflow.speed_mps, inflow.inv_speed_spm) +
             propeller_wrench(params, thrust);
  // everything else, skipped cheaply where the ship or the controls have none of it
  if (step_env.wind) {
    f = f + wind_force_with_heading(env, step_env, cos_psi, sin_psi, u + current_u,
                                    v + current_v);
  }
  if (step_env.thrusters && (state.bow_thrust_ratio != 0.0 || state.stern_thrust_ratio != 0.0)) {
    f = f + thruster_force(params, u, state.bow_thrust_ratio, state.stern_thrust_ratio);
  }
  if (controls.point_force_count > 0) f = f + point_forces_wrench(controls);
  AnchorPull anchor;
  if (state.anchor_deployed) {
    anchor = anchor_pull(params, state, env.depth_m, cos_psi, sin_psi);
    f = f + anchor.wrench;
  }

  // MMG standard eq. 4 about midship, with the x_G coupling; linear in the forces, so the
  // rudder's wrench, the last force of a stage to be known, enters through its own accelerations
  const DerivedShipConstants& c = params.derived;
  const Wrench inertial{c.m_plus_m_y_kg * v * r + c.m_x_G_kgm * r * r, -c.m_plus_m_x_kg * u * r,
                        -c.m_x_G_kgm * u * r};
  const Wrench a = accelerations(c, f + inertial);
  const Wrench& a_rudder = rudder.accel_per_lift;
  StateDot dot;
  dot.u_mps2 = a.X_N + lift * a_rudder.X_N;
  dot.v_mps2 = a.Y_N + lift * a_rudder.Y_N;
  dot.r_radps2 = a.N_Nm + lift * a_rudder.N_Nm;
  // kinematics over ground
  dot.north_mps = cos_psi * u - sin_psi * v + current_n;
  dot.east_mps = sin_psi * u + cos_psi * v + current_e;
  dot.psi_radps = r;
  dot.anchor_north_mps = anchor.drag_north_mps;
  dot.anchor_east_mps = anchor.drag_east_mps;
  // heave, pitch and roll (uncoupled oscillators of seakeeping.hpp)
  const SeakeepingExcitation& waves =
      env.wave_excitation != nullptr ? *env.wave_excitation : c.calm_excitation;
  if (seakeeping) dot.seakeeping = seakeeping_rates(waves, state, env.time_s, wave_phases);
  return dot;
}

}  // namespace lastmile::sim::detail
