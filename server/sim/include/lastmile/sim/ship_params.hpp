#pragma once
/// \file ship_params.hpp
/// Parameters of one ship for the MMG manoeuvring model (Yasukawa & Yoshimura 2015, "Introduction
/// of MMG standard method for ship maneuvering predictions", J Mar Sci Technol 20:37-52).
///
/// Conventions: body frame B has x forward, y starboard, z down, origin amidships (Lpp/2).
/// Non-dimensional ("dash") quantities follow the MMG standard: forces by 0.5 rho L d U^2, the
/// yaw moment by 0.5 rho L^2 d U^2, masses by 0.5 rho L^2 d, the yaw inertia by 0.5 rho L^4 d,
/// lengths by L (= Lpp), v' = v_m / U (v_m: sway at midship), r' = r L / U.
/// A ShipParams is immutable once built (use shipfile::load_ship_file, or fill it by hand and
/// call finalise_ship_params() once); after that it may be shared between threads.

#include <cstdint>
#include <string>

#include "lastmile/sim/seakeeping.hpp"

namespace lastmile::sim {

/// Hull force derivatives in the MMG standard v'-form (eq. 10 of Yasukawa & Yoshimura 2015):
///   X'_H = -R'_0 + X'_vv v'^2 + X'_vr v' r' + X'_rr r'^2 + X'_vvvv v'^4
///   Y'_H = Y'_v v' + Y'_r r' + Y'_vvv v'^3 + Y'_vvr v'^2 r' + Y'_vrr v' r'^2 + Y'_rrr r'^3
///   N'_H = N'_v v' + N'_r r' + N'_vvv v'^3 + N'_vvr v'^2 r' + N'_vrr v' r'^2 + N'_rrr r'^3
/// All values are non-dimensional [-]. The equations of motion carry the added-mass terms
/// (m + m_y) v r and (m + m_x) u r; a file whose derivatives lump them in (the seed's eq. 7-9, the
/// KCS beta-form) is converted by the loader.
struct HullDerivatives {
  double R_0 = 0.0;     ///< straight-running resistance coefficient R'_0 [-] (X'_0 = -R'_0)
  double X_vv = 0.0;    ///< X'_vv [-]
  double X_vr = 0.0;    ///< X'_vr [-]
  double X_rr = 0.0;    ///< X'_rr [-]
  double X_vvvv = 0.0;  ///< X'_vvvv [-]
  double Y_v = 0.0;     ///< Y'_v [-]
  double Y_r = 0.0;     ///< Y'_r [-]
  double Y_vvv = 0.0;   ///< Y'_vvv [-]
  double Y_vvr = 0.0;   ///< Y'_vvr [-]
  double Y_vrr = 0.0;   ///< Y'_vrr [-]
  double Y_rrr = 0.0;   ///< Y'_rrr [-]
  double N_v = 0.0;     ///< N'_v [-]
  double N_r = 0.0;     ///< N'_r [-]
  double N_vvv = 0.0;   ///< N'_vvv [-]
  double N_vvr = 0.0;   ///< N'_vvr [-]
  double N_vrr = 0.0;   ///< N'_vrr [-]
  double N_rrr = 0.0;   ///< N'_rrr [-]
};

/// How the effective wake fraction depends on the propeller inflow angle beta_P = beta - x'_P r'.
enum class WakeModel {
  /// w_P = w_P0 exp(-4 beta_P^2) (the older MMG form, as used by shipmmg)
  exponential,
  /// 1 - w_P = (1 - w_P0) (1 + (1 - exp(-C_1 |beta_P|)) (C_2 - 1)), C_2 by the sign of beta_P
  /// (MMG standard method, Yasukawa & Yoshimura 2015); C_1 = 0 gives a constant wake
  c1_c2,
};

/// Fixed or controllable pitch propeller.
enum class PitchKind { fixed, controllable };

/// The main propeller (one, on the centreline) and its shaft.
struct PropellerParams {
  double diameter_m = 0.0;        ///< D_P [m]
  double x_P_dash = 0.0;          ///< x'_P, longitudinal position / L [-] (negative aft)
  double t_P = 0.0;               ///< thrust deduction factor [-]
  double w_P0 = 0.0;              ///< wake fraction in straight running [-]
  WakeModel wake_model = WakeModel::exponential;  ///< inflow-angle dependence of the wake
  double C_1 = 0.0;               ///< C_1 of the c1_c2 wake model [-]
  double C_2_plus = 1.0;          ///< C_2 for beta_P > 0 [-]
  double C_2_minus = 1.0;         ///< C_2 for beta_P < 0 [-]
  /// K_T = k_0 + k_1 J + k_2 J^2 at the design pitch [-]; at another pitch ratio P/D the model
  /// uses k_0 (P/D) / (P/D)_design + k_1 J + k_2 J^2 (a first approximation for controllable
  /// pitch: zero pitch gives no bollard thrust, negative pitch reverses it)
  double k_0 = 0.0;
  double k_1 = 0.0;               ///< [-]
  double k_2 = 0.0;               ///< [-]
  /// Astern (n < 0) thrust coefficient K_T,astern = kt_astern_0 - kt_astern_1 J, J = u_P/(n D),
  /// thrust T = -rho n^2 D^4 K_T,astern (a two-quadrant linear approximation) [-].
  double kt_astern_0 = 0.0;
  double kt_astern_1 = 0.0;       ///< [-]
  PitchKind pitch_kind = PitchKind::fixed;  ///< fixed or controllable pitch
  double design_pitch_ratio = 1.0;  ///< P/D at 0.7 R for which k_0..k_2 hold [-]
  double min_pitch_ratio = 1.0;     ///< lowest P/D (negative = astern pitch) [-]
  double max_pitch_ratio = 1.0;     ///< highest P/D [-]
  double pitch_rate_per_s = 0.0;    ///< P/D rate limit [1/s]
  double max_rps = 0.0;             ///< highest shaft speed ahead [rev/s]
  double min_rps = 0.0;             ///< lowest shaft speed (negative = astern) [rev/s]
  double shaft_time_constant_s = 1.0;  ///< first-order lag of the shaft speed [s]
  bool right_handed = true;         ///< rotation seen from aft, ahead running
  /// Propeller-induced lateral force Y_P = side_force_ratio * T (sign by the rotation: a
  /// right-handed propeller ahead pushes the stern to starboard), applied at x_P [-]. 0 = off.
  double side_force_ratio = 0.0;
};

/// The rudder, behind the propeller, and its hull interaction factors.
struct RudderParams {
  double area_m2 = 0.0;        ///< A_R, movable rudder area [m^2]
  double span_m = 0.0;         ///< H_R, rudder span [m]
  double f_alpha = 0.0;        ///< rudder lift gradient coefficient [-/rad]
  double t_R = 0.0;            ///< steering resistance deduction factor [-]
  double a_H = 0.0;            ///< rudder force increase factor [-]
  double x_H_dash = 0.0;       ///< x'_H, position of the additional lateral force / L [-]
  double x_R_dash = -0.5;      ///< x'_R, rudder position / L [-]
  double epsilon = 1.0;        ///< wake ratio (1 - w_R)/(1 - w_P) [-]
  double kappa = 0.5;          ///< propeller wash increase factor [-]
  double eta = 1.0;            ///< D_P / H_R [-]
  double l_R_dash = 0.0;       ///< l'_R, effective longitudinal rudder position / L [-]
  double gamma_R_plus = 0.0;   ///< flow straightening coefficient for beta_R > 0 [-]
  double gamma_R_minus = 0.0;  ///< flow straightening coefficient for beta_R < 0 [-]
  double max_angle_rad = 0.0;  ///< hard-over angle [rad]
  double rate_radps = 0.0;     ///< steering gear rate limit [rad/s]
};

/// A transverse tunnel thruster. Positive thrust pushes to starboard.
struct TunnelThrusterParams {
  bool present = false;          ///< fitted or not
  double x_m = 0.0;              ///< longitudinal position from midship [m]
  double max_thrust_N = 0.0;     ///< bollard thrust at full power (from power, see loader) [N]
  double half_effect_speed_mps = 1.5;  ///< forward speed where the effect has halved [m/s]
  double ramp_time_s = 5.0;      ///< time from 0 to full thrust [s]
};

/// Wind loads after Blendermann (1994), "Parameter identification of wind loads on ships",
/// J Wind Eng Ind Aerodyn 51:339-351 (see wind_force() for the formulas).
struct WindParams {
  double frontal_area_m2 = 0.0;   ///< A_F, transverse projected area above water [m^2]
  double lateral_area_m2 = 0.0;   ///< A_L, lateral projected area above water [m^2]
  double length_overall_m = 0.0;  ///< L_oa [m]
  double cd_transverse = 0.0;     ///< CD_t, beam-wind drag coefficient on A_L [-]
  double cd_longitudinal = 0.0;   ///< CD_l, head-wind drag coefficient on A_F [-]
  double cross_force_factor = 0.0;  ///< delta, cross-force parameter [-]
  double lateral_centroid_m = 0.0;  ///< s_L, centroid of A_L forward of midship [m]
};

/// Anchor (one, at the hawse pipe).
struct AnchorParams {
  bool present = false;             ///< fitted or not
  double x_m = 0.0;                 ///< hawse position from midship [m]
  double y_m = 0.0;                 ///< hawse position to starboard [m]
  double chain_scope_m = 0.0;       ///< chain length paid out when let go [m]
  double chain_stiffness_Npm = 0.0; ///< horizontal stiffness once the catenary is taut [N/m]
  double holding_force_N = 0.0;     ///< holding force of anchor plus chain; beyond it, drags [N]
  double drag_relaxation_s = 1.0;   ///< time scale of the anchor dragging [s]
};

/// Constants derived once from the rest by finalise_ship_params(); never set by hand.
struct DerivedShipConstants {
  double mass_kg = 0.0;             ///< m = rho_design * displacement [kg]
  double m_plus_m_x_kg = 0.0;       ///< m + m_x [kg]
  double inv_m_plus_m_x_kg = 0.0;   ///< 1 / (m + m_x) [1/kg]
  double m_plus_m_y_kg = 0.0;       ///< m + m_y [kg]
  double izz_total_kgm2 = 0.0;      ///< I_zG + x_G^2 m + J_z [kg m^2]
  double m_x_G_kgm = 0.0;           ///< m x_G [kg m]
  double inv_sway_yaw_det = 0.0;    ///< 1 / ((m + m_y) izz_total - (m x_G)^2) [1/(kg^2 m^2)]
  double half_L_d_m2 = 0.0;         ///< 0.5 L d [m^2] (times rho U^2: force scale)
  double propeller_D2_m2 = 0.0;     ///< D_P^2 [m^2]
  double wash_factor_m2 = 0.0;      ///< 8 / (pi D_P^2) [1/m^2]
  double x_P_m = 0.0;               ///< propeller position x'_P L [m]
  double rudder_half_area_f_alpha_m2 = 0.0;  ///< 0.5 A_R f_alpha [m^2]
  double x_R_plus_a_H_x_H_m = 0.0;  ///< x_R + a_H x_H [m]
  double shallow_k = 0.0;           ///< 2 d / L, aspect ratio of the shallow-water formulas [-]
  double shallow_cbb_over_l = 0.0;  ///< C_b B / L [-]
  /// Heave, pitch and roll oscillators with no wave forcing: used when the environment has no
  /// wave excitation (free decay in calm water).
  SeakeepingExcitation calm_excitation;
  /// Set anew by every finalise_ship_params() call (never 0 after one): with the object's
  /// address it tells the model's per-step caches which parameters they hold.
  std::uint64_t revision = 0;
};

/// Everything the model needs about one ship. Immutable once finalised.
struct ShipParams {
  std::string name;                  ///< ship name, as in the file
  double length_pp_m = 0.0;          ///< Lpp = L [m]
  double beam_m = 0.0;               ///< B [m]
  double draft_m = 0.0;              ///< d, mean draft [m]
  double displacement_m3 = 0.0;      ///< displacement volume [m^3]
  double block_coefficient = 0.0;    ///< C_b [-]
  double x_G_m = 0.0;                ///< centre of gravity forward of midship [m]
  double yaw_radius_of_gyration_m = 0.0;  ///< k_zz about G [m]
  double design_water_density_kgpm3 = 1025.0;  ///< density for the mass [kg/m^3]
  double m_x_dash = 0.0;             ///< added mass in surge m'_x [-]
  double m_y_dash = 0.0;             ///< added mass in sway m'_y [-]
  double J_z_dash = 0.0;             ///< added yaw moment of inertia J'_z [-]
  HullDerivatives hull;              ///< MMG v'-form hull derivatives
  PropellerParams propeller;         ///< main propeller and shaft
  RudderParams rudder;               ///< rudder and steering gear
  TunnelThrusterParams bow_thruster;     ///< bow tunnel thruster
  TunnelThrusterParams stern_thruster;   ///< stern tunnel thruster
  WindParams wind;                   ///< wind areas and coefficients
  AnchorParams anchor;               ///< anchor and chain
  SeakeepingParams seakeeping;       ///< heave, pitch and roll model (seakeeping.hpp)
  DerivedShipConstants derived;      ///< filled by finalise_ship_params()
};

/// Fills `params.derived` from the other fields (including the calm-water seakeeping
/// oscillators, so `seakeeping` must be valid: seakeeping_params_error() empty). Call it after
/// filling a ShipParams by hand (the ship-file loader calls it), and again after changing any
/// field of a finalised one: the model caches what it derives per step under the revision.
/// Precondition: the primary fields are valid (positive lengths, mass and density); violations
/// abort through LASTMILE_DEMAND.
void finalise_ship_params(ShipParams& params);

}  // namespace lastmile::sim
