#include "lastmile/sim/seakeeping.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <complex>
#include <sstream>

#include "fast_math.hpp"
#include "lastmile/core/angles.hpp"
#include "lastmile/core/units.hpp"
#include "seakeeping_kernels.hpp"

namespace lastmile::sim {

namespace {

using Complex = std::complex<double>;
using core::kGravity_mps2;
using core::kPi;
using core::kTwoPi;

// below these the closed forms are evaluated by their limits (all vanish smoothly)
constexpr double kTinyFrequency_radps = 1e-6;
constexpr double kTinySeriesArgument = 1e-3;
// accepted displaced volume as a fraction of Cb L B0 T
constexpr double kVolumeLowOfBox = 0.8;
constexpr double kVolumeHighOfBox = 1.25;
// tolerances of seakeeping_excitation_is_current()
constexpr double kExcitationSpeedTolerance_mps = 0.02;
constexpr double kExcitationHeadingTolerance_rad = core::deg_to_rad(0.2);

// sin(x) / x
double sinc(double x) {
  if (std::abs(x) < kTinySeriesArgument) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

// 3 (sin x - x cos x) / x^3, the pitch moment shape of Jensen 2004's G (1 at x = 0)
double pitch_shape(double x) {
  if (std::abs(x) < kTinySeriesArgument) return 1.0 - x * x / 10.0;
  return 3.0 * (std::sin(x) - x * std::cos(x)) / (x * x * x);
}

// heave and pitch damping over restoring, b33 / (rho g B) = g A^2 / (B omega_e^3) [s], with
// A = 2 sin(omega_e^2 B / 2g) exp(-omega_e^2 T / g) and B = Cb B0 (Jensen et al. 2004,
// heave and pitch; A after Yamamoto et al. 1986)
double vertical_damping_s(const SeakeepingParams& params, double encounter_abs_radps) {
  if (encounter_abs_radps < kTinyFrequency_radps) return 0.0;
  const double breadth_m = params.block_coefficient * params.breadth_m;
  const double k_encounter = encounter_abs_radps * encounter_abs_radps / kGravity_mps2;
  const double ratio =
      2.0 * std::sin(0.5 * k_encounter * breadth_m) * std::exp(-k_encounter * params.draught_m);
  const double omega3 = encounter_abs_radps * encounter_abs_radps * encounter_abs_radps;
  return kGravity_mps2 * ratio * ratio / (breadth_m * omega3);
}

// sectional roll wave damping [N m s / m] of a prismatic section of breadth B0, draught T and
// area Cb B0 T: rho A B0^2 sqrt(2g/B0) a exp(b w^-1.3) w^d with w = omega_e sqrt(B0/2g), the
// fit of Jensen et al. 2004 (coefficients a, b, d from B0/T in two ranges, B0/T clamped to
// the fit's 1..6; the two ranges do not join at B0/T = 3)
double roll_wave_damping_per_length(const SeakeepingParams& params, double encounter_abs_radps) {
  const double breadth_m = params.breadth_m;
  const double shape = std::clamp(breadth_m / params.draught_m, 1.0, 6.0);
  const bool wide = shape >= 3.0;
  const double a = wide ? 0.256 * shape - 0.286 : -3.94 * shape + 13.69;
  const double b = wide ? -0.11 * shape - 2.55 : -2.12 * shape - 1.89;
  const double d = wide ? 0.033 * shape - 1.419 : 1.16 * shape - 7.97;
  const double omega_hat = encounter_abs_radps * std::sqrt(breadth_m / (2.0 * kGravity_mps2));
  if (omega_hat < kTinySeriesArgument) return 0.0;
  const double area_m2 = params.block_coefficient * breadth_m * params.draught_m;
  const double scale = params.water_density_kgpm3 * area_m2 * breadth_m * breadth_m *
                       std::sqrt(2.0 * kGravity_mps2 / breadth_m);
  // w^-1.3 and w^d from one logarithm
  const double log_omega = std::log(omega_hat);
  return scale * a * std::exp(b * std::exp(-1.3 * log_omega)) * std::exp(d * log_omega);
}

// critical roll damping 2 sqrt(C44 I44) = C44 T_N / pi [N m s / rad]
double roll_critical_damping(const SeakeepingParams& params) {
  return roll_restoring_Nmprad(params) * params.roll_natural_period_s / kPi;
}

// sqrt(a^2 + b^2) for the moderate values of the responses (std::hypot guards against overflow
// and underflow at several times the cost)
double magnitude(double a, double b) { return std::sqrt(a * a + b * b); }

// n / d as n conj(d) / |d|^2 (libgcc's general complex division guards against overflow at
// several times the cost; the oscillator operators d here are of order one)
Complex divide(const Complex& n, const Complex& d) {
  const double inv_norm = 1.0 / (d.real() * d.real() + d.imag() * d.imag());
  return {(n.real() * d.real() + n.imag() * d.imag()) * inv_norm,
          (n.imag() * d.real() - n.real() * d.imag()) * inv_norm};
}

// 1 - (w/wn)^2 + i c w of x''/wn^2 + c x' + x = f at signed encounter frequency w
Complex oscillator_operator(double natural_radps, double damping_s, double encounter_radps) {
  const double ratio = encounter_radps / natural_radps;
  return Complex(1.0 - ratio * ratio, damping_s * encounter_radps);
}

// what every component's response needs, computed once per excitation
struct ModelConstants {
  double heave_natural_radps = 0.0;
  double roll_natural_radps = 0.0;
  double roll_restoring_Nmprad = 0.0;
  double roll_viscous_damping_Nmsprad = 0.0;
};

ModelConstants model_constants(const SeakeepingParams& params) {
  ModelConstants out;
  out.heave_natural_radps = std::sqrt(kGravity_mps2 / (2.0 * params.draught_m));
  out.roll_natural_radps = kTwoPi / params.roll_natural_period_s;
  out.roll_restoring_Nmprad = roll_restoring_Nmprad(params);
  out.roll_viscous_damping_Nmsprad =
      params.roll_viscous_damping_ratio * roll_critical_damping(params);
  return out;
}

// steady complex response per unit wave amplitude of one component, relative to e^{i phase}
// with phase the component's phase at midship (elevation there = a cos(phase))
struct ComponentResponse {
  double encounter_radps = 0.0;
  Complex heave_mpm;
  Complex pitch_radpm;
  Complex roll_radpm;
};

// roll excitation moment over C44 per unit wave amplitude [rad/m], signed with sin(mu)
double roll_moment_over_restoring(const SeakeepingParams& params, const ModelConstants& constants,
                                  double k, double sin_mu, double half_length, double encounter_abs,
                                  double sectional_damping) {
  if (params.roll_excitation == RollExcitation::kEffectiveWaveSlope) {
    return k * sin_mu * std::exp(-0.5 * k * params.draught_m) * std::abs(sinc(half_length)) *
           std::abs(sinc(0.5 * k * std::abs(sin_mu) * params.breadth_m));
  }
  if (encounter_abs <= kTinyFrequency_radps) return 0.0;
  const double g2 = kGravity_mps2 * kGravity_mps2;
  return sin_mu * params.length_m * std::abs(sinc(half_length)) *
         std::sqrt(params.water_density_kgpm3 * g2 * sectional_damping / encounter_abs) /
         constants.roll_restoring_Nmprad;
}

// the Smith factor exp(-k T) of wave number k on a ship of `params`
double smith_factor(const SeakeepingParams& params, double k) {
  return std::exp(-k * params.draught_m);
}

// (`kappa`: smith_factor() of the component's wave number)
ComponentResponse component_response(const SeakeepingParams& params,
                                     const ModelConstants& constants, double frequency_radps,
                                     double speed_mps, double heading_rad, double from_rad,
                                     double kappa) {
  ComponentResponse out;
  const double k = wave_number_radpm(frequency_radps);
  const double relative_rad = heading_rad - (from_rad + kPi);  // Jensen's beta
  const double cos_mu = std::cos(relative_rad);
  const double sin_mu = std::sin(relative_rad);
  out.encounter_radps = frequency_radps - k * speed_mps * cos_mu;
  const double encounter_abs = std::abs(out.encounter_radps);

  // heave and pitch forcing (Jensen et al. 2004): F = kappa f sinc(k_e L / 2) and
  // G = kappa f 24 / (k_e^2 L^3) (sin(k_e L/2) - k_e L/2 cos(k_e L/2)), k_e = k |cos mu|,
  // f = sqrt((1 - kT)^2 + (A^2 / (k B alpha^3))^2) and the Smith factor kappa = exp(-k T)
  const double damping_s = vertical_damping_s(params, encounter_abs);
  const double f = magnitude(1.0 - k * params.draught_m, damping_s * frequency_radps);
  const double k_along = k * cos_mu;
  const double half_length = 0.5 * std::abs(k_along) * params.length_m;
  const double heave_force = kappa * f * sinc(half_length);
  const double pitch_force = kappa * f * k_along * pitch_shape(half_length);
  const Complex vertical =
      oscillator_operator(constants.heave_natural_radps, damping_s, out.encounter_radps);
  out.heave_mpm = divide(Complex(-heave_force, 0.0), vertical);   // z down: -cos(phase)
  out.pitch_radpm = divide(Complex(0.0, -pitch_force), vertical);  // -i G: sin(phase)

  // roll, eq. 25 divided by C44, with B44 = L b44(omega_e) + viscous part
  const double sectional = roll_wave_damping_per_length(params, encounter_abs);
  const double moment = roll_moment_over_restoring(params, constants, k, sin_mu, half_length,
                                                   encounter_abs, sectional);
  const double roll_damping_s =
      (params.length_m * sectional + constants.roll_viscous_damping_Nmsprad) /
      constants.roll_restoring_Nmprad;
  const Complex rolling =
      oscillator_operator(constants.roll_natural_radps, roll_damping_s, out.encounter_radps);
  out.roll_radpm = divide(Complex(0.0, -moment), rolling);  // -i M: sin(phase)
  return out;
}

ComponentResponse component_response(const SeakeepingParams& params, const WaveComponent& wave,
                                     double speed_mps, double heading_rad) {
  return component_response(params, model_constants(params), wave.frequency_radps, speed_mps,
                            heading_rad, wave.from_rad,
                            smith_factor(params, wave_number_radpm(wave.frequency_radps)));
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// whether a and b hold the same numbers, bit for bit
bool same_model(const SeakeepingParams& a, const SeakeepingParams& b) {
  return same_bits(a.length_m, b.length_m) && same_bits(a.breadth_m, b.breadth_m) &&
         same_bits(a.draught_m, b.draught_m) &&
         same_bits(a.block_coefficient, b.block_coefficient) &&
         same_bits(a.displacement_m3, b.displacement_m3) &&
         same_bits(a.water_density_kgpm3, b.water_density_kgpm3) &&
         same_bits(a.gm_transverse_m, b.gm_transverse_m) &&
         same_bits(a.roll_natural_period_s, b.roll_natural_period_s) &&
         same_bits(a.roll_viscous_damping_ratio, b.roll_viscous_damping_ratio) &&
         a.roll_excitation == b.roll_excitation;
}

bool same_wave(const WaveComponent& a, const WaveComponent& b) {
  return same_bits(a.amplitude_m, b.amplitude_m) &&
         same_bits(a.frequency_radps, b.frequency_radps) && same_bits(a.from_rad, b.from_rad) &&
         same_bits(a.phase_rad, b.phase_rad);
}

// forcing (cos, sin coefficients) that gives `response` through the constant oscillator
void equivalent_forcing(const Complex& response, const SeakeepingOscillator& oscillator,
                        double amplitude_m, double encounter_radps, double& cos_coef,
                        double& sin_coef) {
  const double natural = oscillator.natural_frequency_radps;
  const Complex constant =
      oscillator_operator(natural, 2.0 * oscillator.damping_ratio / natural, encounter_radps);
  const Complex forcing = amplitude_m * response * constant;
  cos_coef = forcing.real();
  sin_coef = -forcing.imag();
}

void append_range_error(std::ostringstream& out, const char* field, double value, double low,
                        double high, const char* unit) {
  if (!out.str().empty()) return;
  if (std::isfinite(value) && value >= low && value <= high) return;
  out << "seakeeping." << field << " = " << value << " " << unit << " is outside " << low << ".."
      << high << " " << unit;
}

}  // namespace

std::string seakeeping_params_error(const SeakeepingParams& params) {
  std::ostringstream out;
  append_range_error(out, "length_m", params.length_m, 1.0, 500.0, "m");
  append_range_error(out, "breadth_m", params.breadth_m, 0.5, 100.0, "m");
  append_range_error(out, "draught_m", params.draught_m, 0.1, 40.0, "m");
  append_range_error(out, "block_coefficient", params.block_coefficient, 0.3, 1.0, "(-)");
  append_range_error(out, "displacement_m3", params.displacement_m3, 0.01, 1.0e6, "m^3");
  append_range_error(out, "water_density_kgpm3", params.water_density_kgpm3, 950.0, 1100.0,
                     "kg/m^3");
  append_range_error(out, "gm_transverse_m", params.gm_transverse_m, 0.01, 20.0, "m");
  append_range_error(out, "roll_natural_period_s", params.roll_natural_period_s, 0.3, 100.0, "s");
  append_range_error(out, "roll_viscous_damping_ratio", params.roll_viscous_damping_ratio, 0.0, 1.0,
                     "(-)");
  // a displacement far from the hull's box volume is a scaling error (model vs full scale)
  const double box_m3 =
      params.block_coefficient * params.length_m * params.breadth_m * params.draught_m;
  if (out.str().empty() && !(params.displacement_m3 >= kVolumeLowOfBox * box_m3 &&
                             params.displacement_m3 <= kVolumeHighOfBox * box_m3)) {
    out << "seakeeping.displacement_m3 = " << params.displacement_m3 << " m^3 is not within "
        << kVolumeLowOfBox << ".." << kVolumeHighOfBox << " times Cb L B T = " << box_m3 << " m^3";
  }
  return out.str();
}

double estimate_roll_period_s(double length_m, double breadth_m, double draught_m,
                              double gm_transverse_m) {
  const double factor = 0.373 + 0.023 * breadth_m / draught_m - 0.043 * length_m / 100.0;
  return 2.0 * factor * breadth_m / std::sqrt(gm_transverse_m);
}

double roll_period_from_gyration_s(double roll_gyration_radius_m, double gm_transverse_m) {
  return kTwoPi * roll_gyration_radius_m / std::sqrt(kGravity_mps2 * gm_transverse_m);
}

double roll_restoring_Nmprad(const SeakeepingParams& params) {
  return params.water_density_kgpm3 * kGravity_mps2 * params.displacement_m3 *
         params.gm_transverse_m;
}

double roll_inertia_kgm2(const SeakeepingParams& params) {
  const double scaled_period = params.roll_natural_period_s / kTwoPi;
  return roll_restoring_Nmprad(params) * scaled_period * scaled_period;
}

double heave_natural_period_s(const SeakeepingParams& params) {
  return kTwoPi * std::sqrt(2.0 * params.draught_m / kGravity_mps2);
}

SeakeepingOscillator heave_oscillator(const SeakeepingParams& params) {
  const double natural_radps = std::sqrt(kGravity_mps2 / (2.0 * params.draught_m));
  // mass 1/wn^2, damping c(wn): zeta = c wn / 2
  return {natural_radps, 0.5 * vertical_damping_s(params, natural_radps) * natural_radps};
}

SeakeepingOscillator pitch_oscillator(const SeakeepingParams& params) {
  return heave_oscillator(params);
}

SeakeepingOscillator roll_oscillator(const SeakeepingParams& params) {
  const double natural_radps = kTwoPi / params.roll_natural_period_s;
  const double wave_damping = params.length_m * roll_wave_damping_per_length(params, natural_radps);
  return {natural_radps,
          params.roll_viscous_damping_ratio + wave_damping / roll_critical_damping(params)};
}

SeakeepingExcitation seakeeping_excitation(const SeakeepingParams& params, const WaveField& waves,
                                           double speed_mps, double heading_rad) {
  SeakeepingExcitation out;
  build_seakeeping_excitation(out, params, waves, speed_mps, heading_rad);
  return out;
}

void build_seakeeping_excitation(SeakeepingExcitation& out, const SeakeepingParams& params,
                                 const WaveField& waves, double speed_mps, double heading_rad) {
  // what the last build left that depends on the model and the waves alone is reused
  const bool same_ship = out.built && same_model(out.built_params, params);
  const std::size_t reusable = same_ship ? out.count : 0;
  if (!same_ship) {
    out.heave = heave_oscillator(params);
    out.pitch = pitch_oscillator(params);
    out.roll = roll_oscillator(params);
    out.built_params = params;
  }
  out.built = true;
  out.speed_mps = speed_mps;
  out.heading_rad = heading_rad;
  // terms a larger sea left beyond the new count are cleared: `out` equals what
  // seakeeping_excitation() returns
  const std::size_t count = std::min(waves.count, kMaxWaveComponents);
  for (std::size_t i = count; i < out.count; ++i) {
    out.terms[i] = {};
    out.built_waves[i] = {};
    out.smith_factors[i] = 0.0;
  }
  out.count = count;
  const ModelConstants constants = model_constants(params);
  for (std::size_t i = 0; i < out.count; ++i) {
    const WaveComponent& c = waves.components[i];
    SeakeepingExcitation::Term& term = out.terms[i];
    if (!(i < reusable && same_wave(out.built_waves[i], c))) {
      const double k = wave_number_radpm(c.frequency_radps);
      term.frequency_radps = c.frequency_radps;
      term.k_north_radpm = k * std::cos(c.from_rad);
      term.k_east_radpm = k * std::sin(c.from_rad);
      term.phase_rad = c.phase_rad;
      out.built_waves[i] = c;
      out.smith_factors[i] = smith_factor(params, k);
    }
    const ComponentResponse r = component_response(params, constants, c.frequency_radps, speed_mps,
                                                   heading_rad, c.from_rad, out.smith_factors[i]);
    equivalent_forcing(r.heave_mpm, out.heave, c.amplitude_m, r.encounter_radps, term.heave_cos_m,
                       term.heave_sin_m);
    equivalent_forcing(r.pitch_radpm, out.pitch, c.amplitude_m, r.encounter_radps,
                       term.pitch_cos_rad, term.pitch_sin_rad);
    equivalent_forcing(r.roll_radpm, out.roll, c.amplitude_m, r.encounter_radps, term.roll_cos_rad,
                       term.roll_sin_rad);
  }
}

bool seakeeping_excitation_is_current(const SeakeepingExcitation& excitation, double speed_mps,
                                      double heading_rad) {
  if (!(std::abs(speed_mps - excitation.speed_mps) <= kExcitationSpeedTolerance_mps)) return false;
  // the plain difference where it needs no wrapping (the usual case), angle_diff() otherwise
  double heading_change_rad = heading_rad - excitation.heading_rad;
  if (!(std::abs(heading_change_rad) <= core::kPi)) {
    heading_change_rad = core::angle_diff(heading_rad, excitation.heading_rad);
  }
  return std::abs(heading_change_rad) <= kExcitationHeadingTolerance_rad;
}

SeakeepingState seakeeping_derivatives(const SeakeepingExcitation& excitation,
                                       const SeakeepingState& state, double north_m, double east_m,
                                       double time_s) {
  // at rest in calm water every rate is exactly zero: skip the oscillators
  if (seakeeping_at_rest(excitation.count, state)) return {};
  WavePhases phases;
  wave_phases(excitation, north_m, east_m, time_s, phases);
  return seakeeping_derivatives(excitation, state, phases);
}

void wave_phases(const SeakeepingExcitation& excitation, double north_m, double east_m,
                 double time_s, WavePhases& out) {
  for (std::size_t i = 0; i < excitation.count; ++i) {
    const SeakeepingExcitation::Term& t = excitation.terms[i];
    const double phase = t.frequency_radps * time_s + t.k_north_radpm * north_m +
                         t.k_east_radpm * east_m + t.phase_rad;
    const SinCos trig = phase_sin_cos(phase);
    out.cos[i] = trig.cos;
    out.sin[i] = trig.sin;
  }
}

void advance_wave_phases(const SeakeepingExcitation& excitation, const WavePhases& base,
                         double d_north_m, double d_east_m, double d_time_s, WavePhases& out) {
  detail::advance_phases(detail::OneExcitation{excitation}, base.cos, base.sin, d_north_m,
                         d_east_m, d_time_s, out.cos, out.sin);
}

SeakeepingState seakeeping_derivatives(const SeakeepingExcitation& excitation,
                                       const SeakeepingState& state, const WavePhases& phases) {
  return detail::seakeeping_rates_at<double>(detail::OneExcitation{excitation}, state,
                                             phases.cos, phases.sin);
}

SeakeepingState seakeeping_derivatives(const SeakeepingParams& params, const SeakeepingState& state,
                                       double speed_mps, double heading_rad, double north_m,
                                       double east_m, const WaveField& waves, double time_s) {
  const SeakeepingExcitation excitation =
      seakeeping_excitation(params, waves, speed_mps, heading_rad);
  return seakeeping_derivatives(excitation, state, north_m, east_m, time_s);
}

double steady_heave_amplitude_m(const SeakeepingParams& params, const WaveComponent& wave,
                                double speed_mps, double heading_rad) {
  return wave.amplitude_m *
         std::abs(component_response(params, wave, speed_mps, heading_rad).heave_mpm);
}

double steady_pitch_amplitude_rad(const SeakeepingParams& params, const WaveComponent& wave,
                                  double speed_mps, double heading_rad) {
  return wave.amplitude_m *
         std::abs(component_response(params, wave, speed_mps, heading_rad).pitch_radpm);
}

double steady_roll_amplitude_rad(const SeakeepingParams& params, const WaveComponent& wave,
                                 double speed_mps, double heading_rad) {
  return wave.amplitude_m *
         std::abs(component_response(params, wave, speed_mps, heading_rad).roll_radpm);
}

}  // namespace lastmile::sim
