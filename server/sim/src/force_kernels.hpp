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
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include "fast_math.hpp"
#include "lastmile/sim/ship_model.hpp"
#include "lastmile/sim/ship_params.hpp"

namespace lastmile::sim::detail {

/// A wrench on each lane (see lanes.hpp).
template <class T>
struct LaneWrench {
  T X_N = 0.0;
  T Y_N = 0.0;
  T N_Nm = 0.0;
};
template <class T>
[[gnu::always_inline]] inline LaneWrench<T> operator+(const LaneWrench<T>& a,
                                                      const LaneWrench<T>& b) {
  return {a.X_N + b.X_N, a.Y_N + b.Y_N, a.N_Nm + b.N_Nm};
}
/// The wrench type of the kernels for double (Wrench) and for the lanes (LaneWrench).
template <class T>
using WrenchOf = std::conditional_t<kLanes<T>, LaneWrench<T>, Wrench>;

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
template <class T>
struct BasicHullCoefficients {
  T R0 = 0.0, Xvv = 0.0, Xvr = 0.0, Xrr = 0.0, Xvvvv = 0.0;             ///< [kg/m]..
  T Yv = 0.0, Yr = 0.0, Yvvv = 0.0, Yvvr = 0.0, Yvrr = 0.0, Yrrr = 0.0;  ///< surge/sway
  T Nv = 0.0, Nr = 0.0, Nvvv = 0.0, Nvvr = 0.0, Nvrr = 0.0, Nrrr = 0.0;  ///< yaw
};
using HullCoefficients = BasicHullCoefficients<double>;

/// What the hull, propeller and rudder forces need that holds over a step (density, depth).
template <class T>
struct BasicForceConstants {
  BasicHullCoefficients<T> hull;  ///< dimensional hull derivatives
  T rho_D2_kgpm = 0.0;            ///< rho D_P^2 [kg/m]: thrust = rho D^2 (K_T n^2 D^2)
  T wash_per_N_m2ps2 = 0.0;       ///< 8 / (pi D_P^2 rho): jet speed^2 per newton of thrust
  T wash_per_load = 0.0;          ///< rho D^2 times wash_per_N (8 / pi): per K_T n^2 D^2 [-]
  T rudder_X_kgpm = 0.0;          ///< -(1 - t_R) 0.5 rho A_R f_alpha [kg/m]
  T rudder_Y_kgpm = 0.0;          ///< -(1 + a_H) 0.5 rho A_R f_alpha [kg/m]
  T rudder_N_kg = 0.0;            ///< -(x_R + a_H x_H) 0.5 rho A_R f_alpha [kg]
};
using ForceConstants = BasicForceConstants<double>;

/// N ships' HullCoefficients, ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]] inline BasicHullCoefficients<Lanes<N>> zip(
    const std::array<const HullCoefficients*, N>& s) {
  using H = HullCoefficients;
  return {gather(s, &H::R0),   gather(s, &H::Xvv),  gather(s, &H::Xvr),  gather(s, &H::Xrr),
          gather(s, &H::Xvvvv), gather(s, &H::Yv),  gather(s, &H::Yr),   gather(s, &H::Yvvv),
          gather(s, &H::Yvvr), gather(s, &H::Yvrr), gather(s, &H::Yrrr), gather(s, &H::Nv),
          gather(s, &H::Nr),   gather(s, &H::Nvvv), gather(s, &H::Nvvr), gather(s, &H::Nvrr),
          gather(s, &H::Nrrr)};
}

/// N ships' ForceConstants, ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]] inline BasicForceConstants<Lanes<N>> zip(
    const std::array<const ForceConstants*, N>& s) {
  using C = ForceConstants;
  return {zip(members(s, &C::hull)),        gather(s, &C::rho_D2_kgpm),
          gather(s, &C::wash_per_N_m2ps2),  gather(s, &C::wash_per_load),
          gather(s, &C::rudder_X_kgpm),     gather(s, &C::rudder_Y_kgpm),
          gather(s, &C::rudder_N_kg)};
}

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
template <class T>
struct BasicPropellerInflow {
  T speed_mps = 0.0;      ///< U = sqrt(u^2 + v^2) [m/s]
  T inv_speed_spm = 0.0;  ///< 1 / U [s/m] (0 at rest)
  T beta_rad = 0.0;       ///< drift angle at midship, asin(-v/U) [rad] (0 at rest)
  T r_radps = 0.0;        ///< yaw rate [rad/s] (0 at rest, where r' is taken as zero)
  T u_P_mps = 0.0;        ///< axial inflow to the propeller (1 - w_P) u [m/s]
  T wake_factor = 0.0;    ///< 1 - w_P [-] (1 astern)
};
using PropellerInflow = BasicPropellerInflow<double>;

/// Drift angle and the effective wake (MMG eq. 16, either wake model; no wake when moving
/// astern), with beta_P = beta - x'_P r' and r' = r L / U. For double or the lanes (see lanes.hpp:
/// the lanes leave rest and astern to the scalar code).
template <class T, class F>
[[gnu::always_inline]]
inline BasicPropellerInflow<T> propeller_inflow(const ShipParams& params, T u_mps, T v_mps,
                                                T r_radps, F& fallback) {
  BasicPropellerInflow<T> in;
  const T v2 = v_mps * v_mps;
  const T speed2 = u_mps * u_mps + v2;
  in.speed_mps = sqrt_of(speed2);
  if (rare(in.speed_mps < kInflowRestSpeed_mps, fallback)) {
    in.wake_factor = 1.0 - params.propeller.w_P0;
    in.u_P_mps = u_mps * in.wake_factor;
    return in;
  }
  // 1 / U as U / U^2: the division runs beside the square root instead of after it
  in.inv_speed_spm = in.speed_mps * (1.0 / speed2);
  // the drift angle's sine, and its square from a division of its own (v^2 <= u^2 + v^2, so at
  // most 1), which the arcsine's polynomial takes while the square root is still running
  in.beta_rad = fast_asin_with_square(clamp_of(-v_mps * in.inv_speed_spm, -1.0, 1.0),
                                      v2 / speed2);
  in.r_radps = r_radps;
  if (rare(u_mps <= 0.0, fallback)) {
    // astern: the hull wake does not reach the propeller
    in.wake_factor = 1.0;
    in.u_P_mps = u_mps;
    return in;
  }
  const PropellerParams& p = params.propeller;
  const T beta_P = in.beta_rad - params.derived.x_P_m * r_radps * in.inv_speed_spm;
  T one_minus_w = 1.0 - p.w_P0;
  if (p.wake_model == WakeModel::exponential) {
    one_minus_w = 1.0 - p.w_P0 * fast_exp_minus(4.0 * beta_P * beta_P);
  } else if (p.C_1 > 0.0) {
    // (1 - w_P0) (1 + (1 - e) (C_2 - 1)) as (1 - w_P0) C_2 - (1 - w_P0) (C_2 - 1) e: both
    // factors are ready before the exponential e, which then waits for one product only
    const T C_2 = select(beta_P > 0.0, p.C_2_plus, p.C_2_minus);
    const T full = one_minus_w * C_2;
    const T lost = one_minus_w * (C_2 - 1.0);
    one_minus_w = full - lost * fast_exp_minus(p.C_1 * abs_of(beta_P));
  }
  in.wake_factor = one_minus_w;
  in.u_P_mps = one_minus_w * u_mps;
  return in;
}

/// propeller_inflow() of one ship.
[[gnu::always_inline]]
inline PropellerInflow propeller_inflow(const ShipParams& params, double u_mps, double v_mps,
                                        double r_radps) {
  NoFallback scalar;
  return propeller_inflow(params, u_mps, v_mps, r_radps, scalar);
}

/// K_T n^2 D^2 = a_0 + a_1 u_P + k_2 u_P^2: a_0 and a_1 from the shaft speed and pitch.
template <class T>
struct BasicThrustPolynomial {
  T a_0 = 0.0;  ///< [m^2/s^2]
  T a_1 = 0.0;  ///< [m/s]
};
using ThrustPolynomial = BasicThrustPolynomial<double>;

/// The ThrustPolynomial at shaft speed n_rps and pitch ratio P/D (astern: K_T,astern =
/// kt_astern_0 - kt_astern_1 J, thrust reversed; left to the scalar code by the lanes).
template <class T, class F>
[[gnu::always_inline]]
inline BasicThrustPolynomial<T> thrust_polynomial(const PropellerParams& p, T n_rps,
                                                  T pitch_ratio, F& fallback) {
  const T nD = n_rps * p.diameter_m;
  if (!rare(!(n_rps >= 0.0), fallback)) {
    return {p.k_0 * (pitch_ratio / p.design_pitch_ratio) * nD * nD, p.k_1 * nD};
  }
  return {-p.kt_astern_0 * nD * nD, p.kt_astern_1 * nD};
}

/// thrust_polynomial() of one ship.
[[gnu::always_inline]]
inline ThrustPolynomial thrust_polynomial(const PropellerParams& p, double n_rps,
                                          double pitch_ratio) {
  NoFallback scalar;
  return thrust_polynomial(p, n_rps, pitch_ratio, scalar);
}

/// Thrust [N] for a given inflow and the shaft's thrust_polynomial(): rho D^2 (K_T n^2 D^2)
/// multiplied out, so that n -> 0 stays finite (the k_2 u_P^2 term is a locked propeller's drag).
template <class T>
[[gnu::always_inline]]
inline T thrust_from_inflow(const ShipParams& params, const BasicForceConstants<T>& c, T u_P_mps,
                            const BasicThrustPolynomial<T>& k) {
  return c.rho_D2_kgpm * (k.a_0 + u_P_mps * (k.a_1 + params.propeller.k_2 * u_P_mps));
}

/// The propeller jet's speed squared u_P^2 + 8 T / (rho pi D^2) [m^2/s^2] (MMG eq. 29) for the
/// ship's u_mps, the wake factor 1 - w_P and the shaft's thrust_polynomial(): the same as from
/// thrust_from_inflow(),
/// as a quadratic in the wake factor whose coefficients come from u alone. They are ready
/// before the wake (which waits for the drift angle), so the jet waits for two products after
/// it instead of the inflow, the thrust and the jet's sum in a row.
template <class T>
[[gnu::always_inline]]
inline T jet_speed_squared(const ShipParams& params, const BasicForceConstants<T>& c, T u_mps,
                           T wake_factor, const BasicThrustPolynomial<T>& k) {
  const PropellerParams& p = params.propeller;
  // u_P^2 + w (a_0 + a_1 W u + k_2 W^2 u^2) = (1 + w k_2) u^2 W^2 + w a_1 u W + w a_0
  const T quadratic = (1.0 + c.wash_per_load * p.k_2) * u_mps * u_mps;
  const T linear = c.wash_per_load * k.a_1 * u_mps;
  const T constant = c.wash_per_load * k.a_0;
  return quadratic * (wake_factor * wake_factor) + (linear * wake_factor + constant);
}

/// The rudder's normal force F_N = 0.5 rho A_R f_alpha U_R^2 sin(alpha_R) (MMG eq. 27-35) over
/// 0.5 rho A_R f_alpha: U_R (u_R sin(delta) - v_R cos(delta)), for a given inflow, rudder
/// angle (its sin_cos_rudder()), thrust and the jet's speed squared (jet_speed_squared(), or
/// u_P^2 + wash_per_N thrust). The rudder's wrench is this times the rudder_wrench_per_lift()
/// of the angle: the stages add it after the rest (it comes last in the chain of a stage).
/// u_R^2 = epsilon^2 |eta wash|wash| + (1 - eta) u_P|u_P|| enters U_R directly, so the two
/// square roots of u_R and U_R do not wait on each other.
template <class T>
[[gnu::always_inline]]
inline T rudder_lift(const ShipParams& params, const BasicPropellerInflow<T>& in,
                     const BasicSinCos<T>& delta, T thrust_N, T jet_squared_m2ps2) {
  const RudderParams& R = params.rudder;
  const T u_P = in.u_P_mps;
  // propeller wash from the thrust loading (MMG eq. 29,
  // with 8 K_T/(pi J^2) = 8T/(rho pi D^2 u_P^2)): (1 - kappa) u_P + kappa jet
  T wash = u_P;
  if constexpr (kLanes<T>) {
    // every lane's square root at once; a lane without thrust keeps u_P (and may have taken the
    // root of a negative jet^2, which it discards)
    wash = select(thrust_N > 0.0, (1.0 - R.kappa) * u_P + R.kappa * sqrt_of(jet_squared_m2ps2),
                  u_P);
  } else {
    if (thrust_N > 0.0) wash = (1.0 - R.kappa) * u_P + R.kappa * std::sqrt(jet_squared_m2ps2);
  }
  const T signed_square = R.eta * wash * abs_of(wash) + (1.0 - R.eta) * u_P * abs_of(u_P);
  const T square = abs_of(signed_square);
  // lateral inflow with flow straightening by the sign of beta_R = beta - l'_R r' (MMG eq. 30):
  // v_R = U gamma_R beta_R = gamma_R (U beta - l_R r)
  const T U_beta_R = in.speed_mps * in.beta_rad - R.l_R_dash * params.length_pp_m * in.r_radps;
  const T gamma_R = select(U_beta_R < 0.0, R.gamma_R_minus, R.gamma_R_plus);
  const T v_R = gamma_R * U_beta_R;
  const T U_R = sqrt_of(R.epsilon * R.epsilon * square + v_R * v_R);
  // U_R^2 sin(alpha_R), alpha_R = delta - atan(v_R/u_R) (eq. 27-28), with u_R = epsilon sqrt;
  // epsilon sin(delta) and v_R cos(delta) are ready before the square root
  const T root = copysign_of(sqrt_of(square), signed_square);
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
template <class T>
[[gnu::always_inline]]
inline WrenchOf<T> propeller_wrench(const ShipParams& params, T thrust_N) {
  const PropellerParams& p = params.propeller;
  // a right-handed propeller running ahead pushes the stern to starboard
  const double side_sign = p.right_handed ? 1.0 : -1.0;
  const T Y_P = side_sign * p.side_force_ratio * thrust_N;
  return {(1.0 - p.t_P) * thrust_N, Y_P, Y_P * params.derived.x_P_m};
}

/// Hull wrench (MMG eq. 10 in the form of HullCoefficients), as hull_force(); `speed_mps` and
/// `inv_speed_spm` are sqrt(u^2 + v^2) and its inverse (any value at rest). The lanes leave
/// rest to the scalar code.
template <class T, class F>
[[gnu::always_inline]]
inline WrenchOf<T> hull_wrench(const ShipParams& params, const BasicHullCoefficients<T>& k,
                               T u_mps, T v_mps, T r_radps, T speed_mps, T inv_speed_spm,
                               F& fallback) {
  // the reference speed never falls below r L, so r' stays within [-1, 1] at low speed
  T U = speed_mps;
  T inv_U = inv_speed_spm;
  const T yaw_speed = abs_of(r_radps) * params.length_pp_m;
  if constexpr (kLanes<T>) {
    const auto yawing = yaw_speed > speed_mps;
    U = select(yawing, yaw_speed, U);
    inv_U = select(yawing, 1.0 / yaw_speed, inv_U);
  } else {
    if (yaw_speed > speed_mps) {
      U = yaw_speed;
      inv_U = 1.0 / U;
    }
  }
  if (rare(U < kHullRestSpeed_mps, fallback)) return {};
  // sign of the motion along the hull: +1 ahead, -1 astern, blended near pure sway
  const T ahead = clamp_of(u_mps * inv_U * (1.0 / kAsternBlend), -1.0, 1.0);
  const T v = v_mps;
  const T r = r_radps;
  const T v2 = v * v;
  const T r2 = r * r;
  // surge drag terms and the u-odd terms Y'_r, N'_v follow the motion sign
  const T v4_over_U2 = v2 * v2 * inv_U * inv_U;
  const T X =
      ahead * (-k.R0 * U * U + k.Xvv * v2 + k.Xrr * r2 + k.Xvvvv * v4_over_U2) + k.Xvr * v * r;
  const T Y = U * (k.Yv * v + ahead * k.Yr * r) +
              inv_U * (v2 * (k.Yvvv * v + k.Yvvr * r) + r2 * (k.Yvrr * v + k.Yrrr * r));
  const T N = U * (ahead * k.Nv * v + k.Nr * r) +
              inv_U * (v2 * (k.Nvvv * v + k.Nvvr * r) + r2 * (k.Nvrr * v + k.Nrrr * r));
  return {X, Y, N};
}

/// hull_wrench() of one ship.
[[gnu::always_inline]]
inline Wrench hull_wrench(const ShipParams& params, const HullCoefficients& k, double u_mps,
                          double v_mps, double r_radps, double speed_mps, double inv_speed_spm) {
  NoFallback scalar;
  return hull_wrench(params, k, u_mps, v_mps, r_radps, speed_mps, inv_speed_spm, scalar);
}

}  // namespace lastmile::sim::detail
