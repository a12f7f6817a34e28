#pragma once
/// \file seakeeping.hpp
/// Heave, pitch and roll in waves: the closed-form model of Jensen, Mansour & Olsen (2004,
/// "Estimation of ship motions using closed-form expressions", Ocean Engineering 31:61-85) and
/// Jensen (2001, "Load and global response of ships"), the seed's eq. 23-26, solved in the time
/// domain as three uncoupled linear oscillators.
///
/// Hull: a box of length L, draught T and equivalent breadth B = Cb B0 for heave and pitch;
/// sectional added mass equals the displaced water, so both have the natural frequency
/// sqrt(g / 2T); damping from the sectional wave-amplitude ratio
/// A = 2 sin(omega_e^2 B / 2g) exp(-omega_e^2 T / g); forcing F (heave) and G (pitch) from the
/// length, the Smith correction kappa = exp(-k T) and f = sqrt((1 - kT)^2 + (A^2/(kB alpha^3))^2)
/// with alpha = omega_e / omega. (Some restatements write kappa = exp(-k_e T), k_e = k |cos mu|;
/// that is the same in head and following seas, but lets short beam waves heave the ship by
/// |1 - kT| times their amplitude, so the pressure decay with the full wave number is used.)
/// Roll: eq. 25 with C44 = rho g Vol GM_T (eq. 26), inertia from the natural period T_N, the
/// paper's fitted wave damping of a prismatic section of breadth B0 and area Cb B0 T (its
/// split into two prismatic parts by the waterplane coefficient is not modelled), plus a
/// viscous fraction of critical, and the excitation moment from the Haskind relation (or, as
/// an option, the effective wave slope). Coupling terms are neglected, as in the paper.
/// The closed forms were checked against the paper's restatement in the NetSSE package
/// (Mounet & Nielsen, DTU, netsse/model/ship.py); no code was taken from it.
///
/// Time domain: the paper's coefficients depend on the encounter frequency. Each oscillator
/// keeps one constant mass, damping and stiffness (damping taken at its natural frequency, so
/// free decay is exact), and each wave component's forcing is multiplied by the complex ratio
/// that makes its steady response equal the paper's frequency-domain response at that
/// component's encounter frequency. Regular and irregular seas therefore settle exactly on
/// steady_*_amplitude(); transients are approximate (no memory convolution).
///
/// Phases: heave forcing is in phase with the elevation at midship, pitch with the slope along
/// the ship, roll with the slope across it (the long-wave Froude-Krylov limits; the paper gives
/// amplitudes only). The wave phase comes from the ship's NED position, so turns and speed
/// changes give the right encounter phase.

#include <array>
#include <cstddef>
#include <string>

#include "lastmile/core/units.hpp"
#include "lastmile/sim/waves.hpp"

namespace lastmile::sim {

/// How the roll excitation moment M of eq. 25 is found.
enum class RollExcitation {
  /// Haskind relation from the sectional roll wave damping (Jensen et al. 2004, as the seed
  /// says): M = |sin mu| L |sinc(k_e L / 2)| sqrt(rho g^2 b44(omega_e) / omega_e). The damping
  /// fit vanishes exponentially at low frequency, so long waves (and a slow roll resonance such
  /// as the KCS's 28.5 s) excite almost no roll.
  kHaskind,
  /// Effective wave slope (the Froude-Krylov long-wave limit): M = C44 k sin(mu)
  /// exp(-k T / 2) |sinc(k_e L / 2)| |sinc(k |sin mu| B0 / 2)|; in long beam waves the ship
  /// follows the transverse wave slope, and it rolls most at its natural period.
  kEffectiveWaveSlope,
};

/// Hull data the closed-form seakeeping model needs. Defaults: the KCS (SIMMAN 2008 particulars:
/// Lpp 230 m, B 32.2 m, T 10.8 m, Cb 0.651, 52,030 m^3, GM_T 0.60 m).
struct SeakeepingParams {
  /// Length between perpendiculars L [m], > 0.
  double length_m = 230.0;
  /// Moulded breadth B0 [m], > 0.
  double breadth_m = 32.2;
  /// Mean draught T [m], > 0.
  double draught_m = 10.8;
  /// Block coefficient Cb [-], 0.3..1. Heave and pitch use the breadth Cb B0 (Jensen 2004).
  double block_coefficient = 0.651;
  /// Displaced volume [m^3], 0.8..1.25 times Cb L B0 T.
  double displacement_m3 = 52030.0;
  /// Water density rho [kg/m^3].
  double water_density_kgpm3 = core::kSeaWaterDensity_kgpm3;
  /// Transverse metacentric height GM_T [m], > 0 (corrected for free surfaces).
  double gm_transverse_m = 0.60;
  /// Undamped natural roll period T_N [s], 0.3..100. Default: the IMO estimate
  /// estimate_roll_period_s() for the KCS (28.5 s).
  double roll_natural_period_s = 28.5;
  /// Viscous roll damping (friction, eddies, bilge keels) as a fraction of critical damping
  /// [-], 0..1, added to the wave-radiation damping (Jensen 2004's mu). Default 0.05, a usual
  /// equivalent linear value for a hull without large bilge keels.
  double roll_viscous_damping_ratio = 0.05;
  /// Roll excitation model. Default: the effective wave slope, since the seed's Haskind form
  /// gives almost no roll for a slow-rolling ship such as the KCS (see RollExcitation).
  RollExcitation roll_excitation = RollExcitation::kEffectiveWaveSlope;
};

/// Heave, pitch and roll about the calm-water floating position, and their rates.
struct SeakeepingState {
  /// Heave of the midship point [m], down positive.
  double z_m = 0.0;
  /// Heave velocity [m/s], down positive.
  double w_mps = 0.0;
  /// Roll angle [rad], starboard down positive.
  double phi_rad = 0.0;
  /// Roll rate [rad/s] (d phi / dt; small angles, uncoupled).
  double p_radps = 0.0;
  /// Pitch angle [rad], bow up positive.
  double theta_rad = 0.0;
  /// Pitch rate [rad/s] (d theta / dt).
  double q_radps = 0.0;
};

/// True where every rate of seakeeping_derivatives() is exactly zero: no wave terms
/// (`wave_terms` == 0) and the ship at rest in the water (all of `state` zero). Callers skip the
/// oscillators there, where they would cost more than this test.
inline bool seakeeping_at_rest(std::size_t wave_terms, const SeakeepingState& state) {
  return wave_terms == 0 && state.z_m == 0.0 && state.w_mps == 0.0 && state.phi_rad == 0.0 &&
         state.p_radps == 0.0 && state.theta_rad == 0.0 && state.q_radps == 0.0;
}

/// One oscillator x'' = omega_n^2 (f - x) - 2 zeta omega_n x' of the time-domain model.
struct SeakeepingOscillator {
  /// Undamped natural frequency omega_n [rad/s].
  double natural_frequency_radps = 0.0;
  /// Damping ratio zeta [-] (at the natural frequency).
  double damping_ratio = 0.0;
};

/// Everything seakeeping_derivatives() sums, for one sea, speed and heading: the oscillator
/// constants and, per wave component, its wave-number projections and the cosine and sine
/// coefficients of its forcing. Built by seakeeping_excitation() (costly: about ten
/// transcendental calls per component); rebuild it when the sea, the speed or the heading
/// changes (see seakeeping_excitation_is_current()). Plain value, no heap.
struct SeakeepingExcitation {
  /// Forcing of one wave component: f = cos_coef cos(phase) + sin_coef sin(phase) with
  /// phase = omega t + k_north north + k_east east + phase0.
  struct Term {
    /// Absolute frequency omega [rad/s].
    double frequency_radps = 0.0;
    /// k cos(from) [rad/m].
    double k_north_radpm = 0.0;
    /// k sin(from) [rad/m].
    double k_east_radpm = 0.0;
    /// Phase at the origin at t = 0 [rad].
    double phase_rad = 0.0;
    /// Heave forcing coefficient of cos(phase) [m].
    double heave_cos_m = 0.0;
    /// Heave forcing coefficient of sin(phase) [m].
    double heave_sin_m = 0.0;
    /// Pitch forcing coefficient of cos(phase) [rad].
    double pitch_cos_rad = 0.0;
    /// Pitch forcing coefficient of sin(phase) [rad].
    double pitch_sin_rad = 0.0;
    /// Roll forcing coefficient of cos(phase) [rad].
    double roll_cos_rad = 0.0;
    /// Roll forcing coefficient of sin(phase) [rad].
    double roll_sin_rad = 0.0;
  };
  /// Heave oscillator (natural period 2 pi sqrt(2T/g)).
  SeakeepingOscillator heave;
  /// Pitch oscillator (same natural frequency and damping as heave in this model).
  SeakeepingOscillator pitch;
  /// Roll oscillator (natural period T_N).
  SeakeepingOscillator roll;
  /// Forcing terms; the first `count` are used.
  std::array<Term, kMaxWaveComponents> terms{};
  /// Number of terms in use.
  std::size_t count = 0;
  /// Forward speed the terms were built for [m/s].
  double speed_mps = 0.0;
  /// Heading the terms were built for [rad, clockwise from north].
  double heading_rad = 0.0;
  /// What build_seakeeping_excitation() built the terms from, so that building again in place
  /// for another speed or heading reuses what depends on the model and the waves alone (the
  /// oscillators, each term's wave numbers and Smith factor exp(-k T)); the same bits as a
  /// fresh build. `built` false: nothing to reuse.
  bool built = false;
  /// The model the oscillators and Smith factors are of.
  SeakeepingParams built_params;
  /// The wave component of each term.
  std::array<WaveComponent, kMaxWaveComponents> built_waves{};
  /// exp(-k T) of each term's wave number k and the model's draught T.
  std::array<double, kMaxWaveComponents> smith_factors{};
};

/// Empty string when every field of `params` is in range, otherwise a message naming the first
/// bad field (as "seakeeping.<field>"), its value and the expected unit and range. The
/// displaced volume must also lie within 0.8..1.25 times Cb L B0 T (catches scaling errors).
std::string seakeeping_params_error(const SeakeepingParams& params);

/// IMO roll period estimate (IS Code 2008, part A 2.3.4): T = 2 C B0 / sqrt(GM_T) with
/// C = 0.373 + 0.023 B0/T - 0.043 L/100 [s]; inputs in m. Meant for full-scale ships (the
/// constants are dimensional); give model-scale and small craft a measured T_N instead.
double estimate_roll_period_s(double length_m, double breadth_m, double draught_m,
                              double gm_transverse_m);

/// Roll natural period [s] from the roll radius of gyration k_xx [m] (including added inertia)
/// and GM_T [m]: T_N = 2 pi k_xx / sqrt(g GM_T). For ship files that give k_xx (often
/// 0.35..0.45 B0) instead of T_N.
double roll_period_from_gyration_s(double roll_gyration_radius_m, double gm_transverse_m);

/// Roll restoring coefficient C44 = rho g Vol GM_T = g GM_T Delta [N m / rad] (seed eq. 26).
double roll_restoring_Nmprad(const SeakeepingParams& params);

/// Roll inertia including added inertia, C44 (T_N / 2 pi)^2 [kg m^2].
double roll_inertia_kgm2(const SeakeepingParams& params);

/// Undamped heave and pitch natural period 2 pi sqrt(2 T / g) [s].
double heave_natural_period_s(const SeakeepingParams& params);

/// The time-domain heave oscillator of `params`: omega_n = sqrt(g / 2T), damping ratio from
/// the wave damping at omega_n (about 0.16 for the KCS).
SeakeepingOscillator heave_oscillator(const SeakeepingParams& params);
/// The time-domain pitch oscillator (equal to the heave one in this model).
SeakeepingOscillator pitch_oscillator(const SeakeepingParams& params);
/// The time-domain roll oscillator: omega_n = 2 pi / T_N, damping ratio the viscous ratio plus
/// the wave damping at omega_n over critical.
SeakeepingOscillator roll_oscillator(const SeakeepingParams& params);

/// Builds the excitation of `waves` on a ship of `params` at forward speed speed_mps [m/s] on
/// heading heading_rad [rad, clockwise from north]. Pure; any thread. Precondition: params
/// valid (seakeeping_params_error() empty) and waves built by waves.hpp.
SeakeepingExcitation seakeeping_excitation(const SeakeepingParams& params, const WaveField& waves,
                                           double speed_mps, double heading_rad);

/// seakeeping_excitation() written into `out` in place (the excitation holds room for
/// kMaxWaveComponents terms, and a ship in a turn rebuilds it every few steps): only the terms
/// in use are written, and those a larger sea used before are cleared. Precondition: `out` is
/// value-initialised or was built by these functions (its count tells which terms it used).
void build_seakeeping_excitation(SeakeepingExcitation& out, const SeakeepingParams& params,
                                 const WaveField& waves, double speed_mps, double heading_rad);

/// True while `excitation` is still good for speed_mps and heading_rad: within 0.02 m/s and
/// 0.2 deg of what it was built for (response amplitudes then differ by well under 1 %; the
/// encounter phase is always exact because it comes from the position).
bool seakeeping_excitation_is_current(const SeakeepingExcitation& excitation, double speed_mps,
                                      double heading_rad);

/// Time derivative of `state` (z_m -> w, w_mps -> heave acceleration [m/s^2], and likewise for
/// roll and pitch) with the midship point at NED north_m, east_m [m] at time time_s [s].
/// The fast path: one sine and cosine per wave component, no allocation, pure, any thread.
SeakeepingState seakeeping_derivatives(const SeakeepingExcitation& excitation,
                                       const SeakeepingState& state, double north_m, double east_m,
                                       double time_s);

/// The cosine and sine of each term's phase of one excitation at one place and time: entries
/// 0 .. count - 1 are in use. Plain storage, left uninitialised until filled.
struct WavePhases {
  double cos[kMaxWaveComponents];  ///< cos(phase) of each term [-]
  double sin[kMaxWaveComponents];  ///< sin(phase) of each term [-]
};

/// Fills `out` with the phases of every term of `excitation` with the midship point at NED
/// north_m, east_m [m] at time time_s [s] (one sine and cosine per term).
void wave_phases(const SeakeepingExcitation& excitation, double north_m, double east_m,
                 double time_s, WavePhases& out);

/// Fills `out` with the phases `base` moved on by d_north_m, d_east_m [m] and d_time_s [s]:
/// each term's by angle addition of its small phase change, cheaper than wave_phases() (the
/// integrator's later stages of a step, a fraction of a wavelength from the first).
void advance_wave_phases(const SeakeepingExcitation& excitation, const WavePhases& base,
                         double d_north_m, double d_east_m, double d_time_s, WavePhases& out);

/// seakeeping_derivatives() with the phases of the terms already known (wave_phases() at the
/// midship point and time, or advance_wave_phases()).
SeakeepingState seakeeping_derivatives(const SeakeepingExcitation& excitation,
                                       const SeakeepingState& state, const WavePhases& phases);

/// The same, building the excitation on each call (convenient, about ten times slower per
/// component): seed eq. 23-25 for `waves` at speed_mps [m/s], heading_rad [rad], midship at
/// north_m, east_m [m], time time_s [s].
SeakeepingState seakeeping_derivatives(const SeakeepingParams& params, const SeakeepingState& state,
                                       double speed_mps, double heading_rad, double north_m,
                                       double east_m, const WaveField& waves, double time_s);

/// Steady heave amplitude [m] in the regular wave `wave` at speed_mps [m/s] on heading_rad
/// [rad]: Jensen 2004's closed form |a F| / sqrt((1 - 2kT alpha^2)^2 + (A^2/(kB alpha^2))^2),
/// the frequency-domain solution of eq. 23. Tends to the wave amplitude in long waves.
double steady_heave_amplitude_m(const SeakeepingParams& params, const WaveComponent& wave,
                                double speed_mps, double heading_rad);

/// Steady pitch amplitude [rad] (eq. 24 in the frequency domain, forcing a G). Tends to the
/// wave slope along the ship, a k |cos mu|, in long waves.
double steady_pitch_amplitude_rad(const SeakeepingParams& params, const WaveComponent& wave,
                                  double speed_mps, double heading_rad);

/// Steady roll amplitude [rad] (eq. 25 in the frequency domain):
/// M a / sqrt((C44 - omega_e^2 C44 (T_N/2pi)^2)^2 + omega_e^2 B44(omega_e)^2).
double steady_roll_amplitude_rad(const SeakeepingParams& params, const WaveComponent& wave,
                                 double speed_mps, double heading_rad);

}  // namespace lastmile::sim
