#pragma once
/// \file force_kernels.hpp
/// Internal: the hull, propeller and rudder forces as inline functions, so that
/// derivatives_with_heading() compiles them into one body (they run four times per RK4 step).
/// Always inline: left to itself GCC calls the larger ones out of line from the integrator's
/// step, and every live floating-point value is saved and restored around each call.
/// The public hull_force(), propeller_force(), propeller_thrust() and rudder_force() call these.
/// Everything that holds over a step (water density, depth, the ship's dimensions) is folded
/// into ForceConstants once per step; the stages only do the state-dependent arithmetic.

#include <algorithm>
#include <cmath>

#include "fast_math.hpp"
#include "lastmile/sim/ship_model.hpp"
#include "lastmile/sim/ship_params.hpp"

namespace lastmile::sim::detail {

/// Below this speed [m/s] the drift angle and r' are taken as zero.
inline constexpr double kInflowRestSpeed_mps = 1e-9;
/// Below this speed [m/s] (and yaw-rate speed r L) the hull force is taken as zero.
inline constexpr double kHullRestSpeed_mps = 1e-9;
/// Drift angle band around 90 deg [u' units] in which surge drag terms change sign smoothly.
inline constexpr double kAsternBlend = 0.05;

/// The MMG hull derivatives made dimensional for one water density and depth: each coefficient
/// times 0.5 rho L d, its shallow-water factor and the power of L its term carries, so that
/// eq. 10 multiplied out by U^2 reads (v, r dimensional, U the reference speed)
///   X = ahead (-R0 U^2 + Xvv v^2 + Xrr r^2 + Xvvvv v^4 / U^2) + Xvr v r
///   Y = U (Yv v + ahead Yr r) + (Yvvv v^3 + Yvvr v^2 r + Yvrr v r^2 + Yrrr r^3) / U
///   N = U (Nv ahead v + Nr r) + (Nvvv v^3 + Nvvr v^2 r + Nvrr v r^2 + Nrrr r^3) / U.
struct HullCoefficients {
  double R0 = 0.0, Xvv = 0.0, Xvr = 0.0, Xrr = 0.0, Xvvvv = 0.0;             ///< [kg/m]..
  double Yv = 0.0, Yr = 0.0, Yvvv = 0.0, Yvvr = 0.0, Yvrr = 0.0, Yrrr = 0.0;  ///< surge/sway
  double Nv = 0.0, Nr = 0.0, Nvvv = 0.0, Nvvr = 0.0, Nvrr = 0.0, Nrrr = 0.0;  ///< yaw
};

/// What the hull, propeller and rudder forces need that holds over a step (density, depth).
struct ForceConstants {
  HullCoefficients hull;            ///< dimensional hull derivatives
  double rho_D2_kgpm = 0.0;         ///< rho D_P^2 [kg/m]: thrust = rho D^2 (K_T n^2 D^2)
  double wash_per_N_m2ps2 = 0.0;    ///< 8 / (pi D_P^2 rho): jet speed^2 per newton of thrust
  double wash_per_load = 0.0;       ///< rho D^2 times wash_per_N (8 / pi): per K_T n^2 D^2 [-]
  double rudder_X_kgpm = 0.0;       ///< -(1 - t_R) 0.5 rho A_R f_alpha [kg/m]
  double rudder_Y_kgpm = 0.0;       ///< -(1 + a_H) 0.5 rho A_R f_alpha [kg/m]
  double rudder_N_kg = 0.0;         ///< -(x_R + a_H x_H) 0.5 rho A_R f_alpha [kg]
};

/// The ForceConstants of a ship at water density rho with the given shallow-water factors.
inline ForceConstants force_constants(const ShipParams& params, const ShallowWaterFactors& sh,
                                      double rho_kgpm3) {
  const double L = params.length_pp_m;
  const double L2 = L * L;
  const double q = rho_kgpm3 * params.derived.half_L_d_m2;
  const double qL = q * L;
  const HullDerivatives& h = params.hull;
  ForceConstants c;
  HullCoefficients& k = c.hull;
  k.R0 = q * h.R_0 * sh.R_0;
  k.Xvv = q * h.X_vv;
  k.Xvr = qL * h.X_vr * sh.X_vr;
  k.Xrr = q * L2 * h.X_rr;
  k.Xvvvv = q * h.X_vvvv;
  k.Yv = q * h.Y_v * sh.Y_v;
  k.Yr = qL * h.Y_r * sh.Y_r;
  k.Yvvv = q * h.Y_vvv;
  k.Yvvr = qL * h.Y_vvr;
  k.Yvrr = q * L2 * h.Y_vrr;
  k.Yrrr = qL * L2 * h.Y_rrr;
  k.Nv = qL * h.N_v * sh.N_v;
  k.Nr = qL * L * h.N_r * sh.N_r;
  k.Nvvv = qL * h.N_vvv;
  k.Nvvr = qL * L * h.N_vvr * sh.N_vvr_vrr;
  k.Nvrr = qL * L2 * h.N_vrr * sh.N_vvr_vrr;
  k.Nrrr = qL * L2 * L * h.N_rrr;
  const DerivedShipConstants& d = params.derived;
  c.rho_D2_kgpm = rho_kgpm3 * d.propeller_D2_m2;
  c.wash_per_N_m2ps2 = d.wash_factor_m2 / rho_kgpm3;
  c.wash_per_load = c.rho_D2_kgpm * c.wash_per_N_m2ps2;
  const double lift = rho_kgpm3 * d.rudder_half_area_f_alpha_m2;
  c.rudder_X_kgpm = -(1.0 - params.rudder.t_R) * lift;
  c.rudder_Y_kgpm = -(1.0 + params.rudder.a_H) * lift;
  c.rudder_N_kg = -d.x_R_plus_a_H_x_H_m * lift;
  return c;
}

/// Flow at the propeller for a through-water motion (u, v at midship, r).
struct PropellerInflow {
  double speed_mps = 0.0;    ///< U = sqrt(u^2 + v^2) [m/s]
  double inv_speed_spm = 0.0;  ///< 1 / U [s/m] (0 at rest)
  double beta_rad = 0.0;     ///< drift angle at midship, asin(-v/U) [rad] (0 at rest)
  double r_radps = 0.0;      ///< yaw rate [rad/s] (0 at rest, where r' is taken as zero)
  double u_P_mps = 0.0;      ///< axial inflow to the propeller (1 - w_P) u [m/s]
  double wake_factor = 0.0;  ///< 1 - w_P [-] (1 astern)
};

/// Drift angle and the effective wake (MMG eq. 16, either wake model; no wake when moving
/// astern), with beta_P = beta - x'_P r' and r' = r L / U.
[[gnu::always_inline]]
inline PropellerInflow propeller_inflow(const ShipParams& params, double u_mps, double v_mps,
                                        double r_radps) {
  PropellerInflow in;
  const double v2 = v_mps * v_mps;
  const double speed2 = u_mps * u_mps + v2;
  in.speed_mps = std::sqrt(speed2);
  if (in.speed_mps < kInflowRestSpeed_mps) {
    in.wake_factor = 1.0 - params.propeller.w_P0;
    in.u_P_mps = u_mps * in.wake_factor;
    return in;
  }
  // 1 / U as U / U^2: the division runs beside the square root instead of after it
  in.inv_speed_spm = in.speed_mps * (1.0 / speed2);
  // the drift angle's sine, and its square from a division of its own (v^2 <= u^2 + v^2, so at
  // most 1), which the arcsine's polynomial takes while the square root is still running
  in.beta_rad = fast_asin_with_square(std::clamp(-v_mps * in.inv_speed_spm, -1.0, 1.0),
                                      v2 / speed2);
  in.r_radps = r_radps;
  if (u_mps <= 0.0) {
    // astern: the hull wake does not reach the propeller
    in.wake_factor = 1.0;
    in.u_P_mps = u_mps;
    return in;
  }
  const PropellerParams& p = params.propeller;
  const double beta_P = in.beta_rad - params.derived.x_P_m * r_radps * in.inv_speed_spm;
  double one_minus_w = 1.0 - p.w_P0;
  if (p.wake_model == WakeModel::exponential) {
    one_minus_w = 1.0 - p.w_P0 * fast_exp_minus(4.0 * beta_P * beta_P);
  } else if (p.C_1 > 0.0) {
    // (1 - w_P0) (1 + (1 - e) (C_2 - 1)) as (1 - w_P0) C_2 - (1 - w_P0) (C_2 - 1) e: both
    // factors are ready before the exponential e, which then waits for one product only
    const double C_2 = beta_P > 0.0 ? p.C_2_plus : p.C_2_minus;
    const double full = one_minus_w * C_2;
    const double lost = one_minus_w * (C_2 - 1.0);
    one_minus_w = full - lost * fast_exp_minus(p.C_1 * std::abs(beta_P));
  }
  in.wake_factor = one_minus_w;
  in.u_P_mps = one_minus_w * u_mps;
  return in;
}

/// K_T n^2 D^2 = a_0 + a_1 u_P + k_2 u_P^2: a_0 and a_1 from the shaft speed and pitch.
struct ThrustPolynomial {
  double a_0 = 0.0;  ///< [m^2/s^2]
  double a_1 = 0.0;  ///< [m/s]
};

/// The ThrustPolynomial at shaft speed n_rps and pitch ratio P/D (astern: K_T,astern =
/// kt_astern_0 - kt_astern_1 J, thrust reversed).
[[gnu::always_inline]]
inline ThrustPolynomial thrust_polynomial(const PropellerParams& p, double n_rps,
                                          double pitch_ratio) {
  const double nD = n_rps * p.diameter_m;
  if (n_rps >= 0.0) return {p.k_0 * (pitch_ratio / p.design_pitch_ratio) * nD * nD, p.k_1 * nD};
  return {-p.kt_astern_0 * nD * nD, p.kt_astern_1 * nD};
}

/// Thrust [N] for a given inflow and the shaft's thrust_polynomial(): rho D^2 (K_T n^2 D^2)
/// multiplied out, so that n -> 0 stays finite (the k_2 u_P^2 term is a locked propeller's drag).
[[gnu::always_inline]]
inline double thrust_from_inflow(const ShipParams& params, const ForceConstants& c,
                                 double u_P_mps, const ThrustPolynomial& k) {
  return c.rho_D2_kgpm * (k.a_0 + u_P_mps * (k.a_1 + params.propeller.k_2 * u_P_mps));
}

/// The propeller jet's speed squared u_P^2 + 8 T / (rho pi D^2) [m^2/s^2] (MMG eq. 29) for the
/// ship's u_mps, the wake factor 1 - w_P and the shaft's thrust_polynomial(): the same as from
/// thrust_from_inflow(),
/// as a quadratic in the wake factor whose coefficients come from u alone. They are ready
/// before the wake (which waits for the drift angle), so the jet waits for two products after
/// it instead of the inflow, the thrust and the jet's sum in a row.
[[gnu::always_inline]]
inline double jet_speed_squared(const ShipParams& params, const ForceConstants& c, double u_mps,
                                double wake_factor, const ThrustPolynomial& k) {
  const PropellerParams& p = params.propeller;
  // u_P^2 + w (a_0 + a_1 W u + k_2 W^2 u^2) = (1 + w k_2) u^2 W^2 + w a_1 u W + w a_0
  const double quadratic = (1.0 + c.wash_per_load * p.k_2) * u_mps * u_mps;
  const double linear = c.wash_per_load * k.a_1 * u_mps;
  const double constant = c.wash_per_load * k.a_0;
  return quadratic * (wake_factor * wake_factor) + (linear * wake_factor + constant);
}

/// The rudder's normal force F_N = 0.5 rho A_R f_alpha U_R^2 sin(alpha_R) (MMG eq. 27-35) over
/// 0.5 rho A_R f_alpha: U_R (u_R sin(delta) - v_R cos(delta)), for a given inflow, rudder
/// angle (its sin_cos_rudder()), thrust and the jet's speed squared (jet_speed_squared(), or
/// u_P^2 + wash_per_N thrust). The rudder's wrench is this times the rudder_wrench_per_lift()
/// of the angle: the stages add it after the rest (it comes last in the chain of a stage).
/// u_R^2 = epsilon^2 |eta wash|wash| + (1 - eta) u_P|u_P|| enters U_R directly, so the two
/// square roots of u_R and U_R do not wait on each other.
[[gnu::always_inline]]
inline double rudder_lift(const ShipParams& params, const PropellerInflow& in,
                          const SinCos& delta, double thrust_N, double jet_squared_m2ps2) {
  const RudderParams& R = params.rudder;
  const double u_P = in.u_P_mps;
  // propeller wash from the thrust loading (MMG eq. 29,
  // with 8 K_T/(pi J^2) = 8T/(rho pi D^2 u_P^2)): (1 - kappa) u_P + kappa jet
  double wash = u_P;
  if (thrust_N > 0.0) wash = (1.0 - R.kappa) * u_P + R.kappa * std::sqrt(jet_squared_m2ps2);
  const double signed_square = R.eta * wash * std::abs(wash) + (1.0 - R.eta) * u_P * std::abs(u_P);
  const double square = std::abs(signed_square);
  // lateral inflow with flow straightening by the sign of beta_R = beta - l'_R r' (MMG eq. 30):
  // v_R = U gamma_R beta_R = gamma_R (U beta - l_R r)
  const double U_beta_R = in.speed_mps * in.beta_rad - R.l_R_dash * params.length_pp_m * in.r_radps;
  const double gamma_R = U_beta_R < 0.0 ? R.gamma_R_minus : R.gamma_R_plus;
  const double v_R = gamma_R * U_beta_R;
  const double U_R = std::sqrt(R.epsilon * R.epsilon * square + v_R * v_R);
  // U_R^2 sin(alpha_R), alpha_R = delta - atan(v_R/u_R) (eq. 27-28), with u_R = epsilon sqrt;
  // epsilon sin(delta) and v_R cos(delta) are ready before the square root
  const double root = std::copysign(std::sqrt(square), signed_square);
  return U_R * (root * (R.epsilon * delta.sin) - v_R * delta.cos);
}

/// The rudder's wrench per unit of rudder_lift() at a rudder angle (its sin_cos_rudder()).
[[gnu::always_inline]]
inline Wrench rudder_wrench_per_lift(const ForceConstants& c, const SinCos& delta) {
  return {c.rudder_X_kgpm * delta.sin, c.rudder_Y_kgpm * delta.cos, c.rudder_N_kg * delta.cos};
}

/// Rudder wrench (MMG eq. 27-35): rudder_lift() times rudder_wrench_per_lift().
[[gnu::always_inline]]
inline Wrench rudder_from_inflow(const ShipParams& params, const ForceConstants& c,
                                 const PropellerInflow& in, const SinCos& delta,
                                 double thrust_N, double jet_squared_m2ps2) {
  const double g = rudder_lift(params, in, delta, thrust_N, jet_squared_m2ps2);
  const Wrench per = rudder_wrench_per_lift(c, delta);
  return {per.X_N * g, per.Y_N * g, per.N_Nm * g};
}

/// Propeller wrench (thrust less deduction, side force) for a given thrust, as propeller_force().
[[gnu::always_inline]]
inline Wrench propeller_wrench(const ShipParams& params, double thrust_N) {
  const PropellerParams& p = params.propeller;
  // a right-handed propeller running ahead pushes the stern to starboard
  const double side_sign = p.right_handed ? 1.0 : -1.0;
  const double Y_P = side_sign * p.side_force_ratio * thrust_N;
  return {(1.0 - p.t_P) * thrust_N, Y_P, Y_P * params.derived.x_P_m};
}

/// Hull wrench (MMG eq. 10 in the form of HullCoefficients), as hull_force(); `speed_mps` and
/// `inv_speed_spm` are sqrt(u^2 + v^2) and its inverse (any value at rest).
[[gnu::always_inline]]
inline Wrench hull_wrench(const ShipParams& params, const HullCoefficients& k, double u_mps,
                          double v_mps, double r_radps, double speed_mps, double inv_speed_spm) {
  // the reference speed never falls below r L, so r' stays within [-1, 1] at low speed
  double U = speed_mps;
  double inv_U = inv_speed_spm;
  const double yaw_speed = std::abs(r_radps) * params.length_pp_m;
  if (yaw_speed > speed_mps) {
    U = yaw_speed;
    inv_U = 1.0 / U;
  }
  if (U < kHullRestSpeed_mps) return {};
  // sign of the motion along the hull: +1 ahead, -1 astern, blended near pure sway
  const double ahead = std::clamp(u_mps * inv_U * (1.0 / kAsternBlend), -1.0, 1.0);
  const double v = v_mps;
  const double r = r_radps;
  const double v2 = v * v;
  const double r2 = r * r;
  // surge drag terms and the u-odd terms Y'_r, N'_v follow the motion sign
  const double v4_over_U2 = v2 * v2 * inv_U * inv_U;
  const double X =
      ahead * (-k.R0 * U * U + k.Xvv * v2 + k.Xrr * r2 + k.Xvvvv * v4_over_U2) + k.Xvr * v * r;
  const double Y = U * (k.Yv * v + ahead * k.Yr * r) +
                   inv_U * (v2 * (k.Yvvv * v + k.Yvvr * r) + r2 * (k.Yvrr * v + k.Yrrr * r));
  const double N = U * (ahead * k.Nv * v + k.Nr * r) +
                   inv_U * (v2 * (k.Nvvv * v + k.Nvvr * r) + r2 * (k.Nvrr * v + k.Nrrr * r));
  return {X, Y, N};
}

}  // namespace lastmile::sim::detail
