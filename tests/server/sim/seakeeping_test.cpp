#include "lastmile/sim/seakeeping.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "lastmile/core/units.hpp"
#include "lastmile/sim/waves.hpp"

using namespace lastmile::sim;
using lastmile::core::deg_to_rad;
using lastmile::core::kGravity_mps2;
using lastmile::core::kPi;
using lastmile::core::kTwoPi;

namespace {

constexpr double kAmplitudeTolerance = 0.02;
constexpr double kPeriodTolerance = 0.01;

SeakeepingState add_scaled(const SeakeepingState& s, const SeakeepingState& d, double h) {
  return {s.z_m + h * d.z_m,         s.w_mps + h * d.w_mps,         s.phi_rad + h * d.phi_rad,
          s.p_radps + h * d.p_radps, s.theta_rad + h * d.theta_rad, s.q_radps + h * d.q_radps};
}

// classic RK4 with the ship running straight through the origin at speed U on heading psi
SeakeepingState rk4_step(const SeakeepingExcitation& excitation, const SeakeepingState& s,
                         double t_s, double dt_s) {
  const double u = excitation.speed_mps;
  const double cn = std::cos(excitation.heading_rad);
  const double ce = std::sin(excitation.heading_rad);
  const auto f = [&](const SeakeepingState& x, double t) {
    return seakeeping_derivatives(excitation, x, u * t * cn, u * t * ce, t);
  };
  const SeakeepingState k1 = f(s, t_s);
  const SeakeepingState k2 = f(add_scaled(s, k1, 0.5 * dt_s), t_s + 0.5 * dt_s);
  const SeakeepingState k3 = f(add_scaled(s, k2, 0.5 * dt_s), t_s + 0.5 * dt_s);
  const SeakeepingState k4 = f(add_scaled(s, k3, dt_s), t_s + dt_s);
  SeakeepingState out = s;
  out = add_scaled(out, k1, dt_s / 6.0);
  out = add_scaled(out, k2, dt_s / 3.0);
  out = add_scaled(out, k3, dt_s / 3.0);
  return add_scaled(out, k4, dt_s / 6.0);
}

struct Peaks {
  double heave_m = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

// largest magnitudes over the window [settle_s, settle_s + window_s]
Peaks settled_peaks(const SeakeepingExcitation& excitation, double settle_s, double window_s,
                    double dt_s) {
  SeakeepingState s;
  Peaks peaks;
  double t = 0.0;
  while (t < settle_s + window_s) {
    s = rk4_step(excitation, s, t, dt_s);
    t += dt_s;
    if (t < settle_s) continue;
    peaks.heave_m = std::max(peaks.heave_m, std::abs(s.z_m));
    peaks.pitch_rad = std::max(peaks.pitch_rad, std::abs(s.theta_rad));
    peaks.roll_rad = std::max(peaks.roll_rad, std::abs(s.phi_rad));
  }
  return peaks;
}

enum class Mode { kHeave, kPitch, kRoll };

double coordinate(const SeakeepingState& s, Mode mode) {
  if (mode == Mode::kHeave) return s.z_m;
  if (mode == Mode::kPitch) return s.theta_rad;
  return s.phi_rad;
}

// mean period between upward zero crossings of a free decay from a unit displacement
double decay_period_s(const SeakeepingParams& params, Mode mode, double natural_period_s) {
  const SeakeepingExcitation calm = seakeeping_excitation(params, calm_sea(), 0.0, 0.0);
  SeakeepingState s;
  if (mode == Mode::kHeave) s.z_m = 1.0;
  if (mode == Mode::kPitch) s.theta_rad = 0.01;
  if (mode == Mode::kRoll) s.phi_rad = 0.1;
  const double dt_s = natural_period_s / 2000.0;
  std::vector<double> crossings;
  double t = 0.0;
  double previous = coordinate(s, mode);
  while (crossings.size() < 4 && t < 40.0 * natural_period_s) {
    s = rk4_step(calm, s, t, dt_s);
    t += dt_s;
    const double current = coordinate(s, mode);
    if (previous < 0.0 && current >= 0.0) {
      crossings.push_back(t - dt_s * current / (current - previous));
    }
    previous = current;
  }
  REQUIRE(crossings.size() >= 2);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double damped_period_s(const SeakeepingOscillator& o) {
  return kTwoPi / (o.natural_frequency_radps * std::sqrt(1.0 - o.damping_ratio * o.damping_ratio));
}

}  // namespace

TEST_CASE("the default KCS parameters are valid and bad ones are named with their unit") {
  const SeakeepingParams kcs;
  CHECK(seakeeping_params_error(kcs).empty());
  SeakeepingParams bad = kcs;
  bad.gm_transverse_m = -0.3;
  const std::string message = seakeeping_params_error(bad);
  CHECK(message.find("seakeeping.gm_transverse_m") != std::string::npos);
  CHECK(message.find("-0.3") != std::string::npos);
  CHECK(message.find(" m ") != std::string::npos);
  bad = kcs;
  bad.displacement_m3 = 5203.0;  // a factor 10 off the hull's Cb L B T
  CHECK(seakeeping_params_error(bad).find("seakeeping.displacement_m3") != std::string::npos);
  bad = kcs;
  bad.roll_natural_period_s = std::nan("");
  CHECK(seakeeping_params_error(bad).find("roll_natural_period_s") != std::string::npos);
  // the default roll period is the IMO estimate for the KCS
  CHECK(estimate_roll_period_s(kcs.length_m, kcs.breadth_m, kcs.draught_m, kcs.gm_transverse_m) ==
        doctest::Approx(kcs.roll_natural_period_s).epsilon(0.005));
}

TEST_CASE("a roll period from the radius of gyration matches the pendulum formula") {
  const SeakeepingParams kcs;
  // k_xx = T_N sqrt(g GM) / 2 pi, and back
  const double gyration_m =
      kcs.roll_natural_period_s * std::sqrt(kGravity_mps2 * kcs.gm_transverse_m) / kTwoPi;
  CHECK(roll_period_from_gyration_s(gyration_m, kcs.gm_transverse_m) ==
        doctest::Approx(kcs.roll_natural_period_s));
  // and the inertia it implies is the displaced mass times k_xx^2
  SeakeepingParams p = kcs;
  p.roll_natural_period_s = roll_period_from_gyration_s(0.4 * kcs.breadth_m, kcs.gm_transverse_m);
  const double mass_kg = kcs.water_density_kgpm3 * kcs.displacement_m3;
  CHECK(roll_inertia_kgm2(p) == doctest::Approx(mass_kg * 0.16 * kcs.breadth_m * kcs.breadth_m));
}

TEST_CASE("roll restoring equals g GM_T times the displaced mass") {
  const SeakeepingParams kcs;
  const double c44 = roll_restoring_Nmprad(kcs);
  CHECK(c44 == doctest::Approx(kcs.water_density_kgpm3 * kcs.displacement_m3 * kGravity_mps2 *
                               kcs.gm_transverse_m));
  // a heeled ship at rest in calm water feels -C44 phi through its roll inertia
  SeakeepingState heeled;
  heeled.phi_rad = 0.07;
  const SeakeepingState dot =
      seakeeping_derivatives(kcs, heeled, 0.0, 0.0, 0.0, 0.0, calm_sea(), 0.0);
  CHECK(roll_inertia_kgm2(kcs) * dot.p_radps == doctest::Approx(-c44 * heeled.phi_rad));
  CHECK(dot.w_mps == 0.0);
  CHECK(dot.q_radps == 0.0);
}

TEST_CASE("calm water leaves a ship at rest at rest") {
  const SeakeepingParams kcs;
  const SeakeepingExcitation calm = seakeeping_excitation(kcs, calm_sea(), 8.0, 1.0);
  SeakeepingState s;
  for (int i = 0; i < 2000; ++i) s = rk4_step(calm, s, 0.05 * i, 0.05);
  CHECK(s.z_m == 0.0);
  CHECK(s.w_mps == 0.0);
  CHECK(s.phi_rad == 0.0);
  CHECK(s.p_radps == 0.0);
  CHECK(s.theta_rad == 0.0);
  CHECK(s.q_radps == 0.0);
  // a zero-amplitude wave is calm water too
  const SeakeepingExcitation flat =
      seakeeping_excitation(kcs, regular_wave(0.0, 9.0, 0.5), 8.0, 1.0);
  const SeakeepingState dot = seakeeping_derivatives(flat, SeakeepingState{}, 100.0, -30.0, 12.0);
  CHECK(dot.w_mps == 0.0);
  CHECK(dot.p_radps == 0.0);
  CHECK(dot.q_radps == 0.0);
}

TEST_CASE("free decay periods equal the damped natural periods of heave pitch and roll") {
  const SeakeepingParams kcs;
  const double heave_period = heave_natural_period_s(kcs);
  CHECK(heave_period == doctest::Approx(kTwoPi * std::sqrt(2.0 * kcs.draught_m / kGravity_mps2)));
  const SeakeepingOscillator heave = heave_oscillator(kcs);
  const SeakeepingOscillator pitch = pitch_oscillator(kcs);
  const SeakeepingOscillator roll = roll_oscillator(kcs);
  CHECK(kTwoPi / heave.natural_frequency_radps == doctest::Approx(heave_period));
  CHECK(kTwoPi / roll.natural_frequency_radps == doctest::Approx(kcs.roll_natural_period_s));
  CAPTURE(heave.damping_ratio);
  CAPTURE(roll.damping_ratio);
  CHECK(heave.damping_ratio > 0.0);
  CHECK(heave.damping_ratio < 0.5);
  CHECK(roll.damping_ratio >= kcs.roll_viscous_damping_ratio);
  CHECK(decay_period_s(kcs, Mode::kHeave, heave_period) ==
        doctest::Approx(damped_period_s(heave)).epsilon(kPeriodTolerance));
  CHECK(decay_period_s(kcs, Mode::kPitch, heave_period) ==
        doctest::Approx(damped_period_s(pitch)).epsilon(kPeriodTolerance));
  CHECK(decay_period_s(kcs, Mode::kRoll, kcs.roll_natural_period_s) ==
        doctest::Approx(damped_period_s(roll)).epsilon(kPeriodTolerance));
  // with light damping the decay period is the undamped natural period itself
  CHECK(decay_period_s(kcs, Mode::kRoll, kcs.roll_natural_period_s) ==
        doctest::Approx(kcs.roll_natural_period_s).epsilon(kPeriodTolerance));
}

TEST_CASE("the response to a regular wave settles on the closed-form steady amplitudes") {
  for (const RollExcitation model :
       {RollExcitation::kHaskind, RollExcitation::kEffectiveWaveSlope}) {
    SeakeepingParams kcs;
    kcs.roll_excitation = model;
    CAPTURE(static_cast<int>(model));
    struct Case {
      double amplitude_m, period_s, from_deg, heading_deg, speed_mps;
    };
    const Case cases[] = {
        {1.0, 11.0, 0.0, 0.0, 7.0},    // head seas
        {1.0, 14.0, 60.0, 0.0, 5.0},   // bow quartering
        {0.5, 26.0, 90.0, 0.0, 0.0},   // beam seas near roll resonance
        {1.0, 16.0, 150.0, 0.0, 6.0},  // stern quartering
    };
    for (const Case& c : cases) {
      CAPTURE(c.period_s);
      CAPTURE(c.from_deg);
      const WaveField wave = regular_wave(c.amplitude_m, c.period_s, deg_to_rad(c.from_deg));
      const double heading = deg_to_rad(c.heading_deg);
      const SeakeepingExcitation excitation =
          seakeeping_excitation(kcs, wave, c.speed_mps, heading);
      const Peaks peaks = settled_peaks(excitation, 2000.0, 400.0, 0.05);
      const WaveComponent& component = wave.components[0];
      const double heave = steady_heave_amplitude_m(kcs, component, c.speed_mps, heading);
      const double pitch = steady_pitch_amplitude_rad(kcs, component, c.speed_mps, heading);
      const double roll = steady_roll_amplitude_rad(kcs, component, c.speed_mps, heading);
      CAPTURE(heave);
      CAPTURE(pitch);
      CAPTURE(roll);
      CHECK(peaks.heave_m == doctest::Approx(heave).epsilon(kAmplitudeTolerance));
      CHECK(peaks.pitch_rad == doctest::Approx(pitch).epsilon(kAmplitudeTolerance));
      if (c.from_deg != 0.0) {
        CHECK(peaks.roll_rad == doctest::Approx(roll).epsilon(kAmplitudeTolerance));
      } else {
        CHECK(peaks.roll_rad < 1e-12);
      }
    }
  }
}

TEST_CASE("in long waves heave tends to the wave amplitude and pitch to the wave slope") {
  const SeakeepingParams kcs;
  for (const double heading_deg : {180.0, 135.0, 30.0}) {
    CAPTURE(heading_deg);
    const double mu = deg_to_rad(heading_deg);  // heading relative to the wave travel
    double first_heave_error = -1.0;
    double first_pitch_error = -1.0;
    double heave_error = 1.0;
    double pitch_error = 1.0;
    for (const double period_s : {30.0, 60.0, 120.0, 300.0}) {
      CAPTURE(period_s);
      WaveComponent wave{1.0, kTwoPi / period_s, 0.0, 0.0};
      const double heading = mu + kPi;  // heading = wave travel + mu, the wave comes from 0
      const double slope =
          wave.amplitude_m * wave_number_radpm(wave.frequency_radps) * std::abs(std::cos(mu));
      heave_error =
          std::abs(steady_heave_amplitude_m(kcs, wave, 0.0, heading) / wave.amplitude_m - 1.0);
      pitch_error = std::abs(steady_pitch_amplitude_rad(kcs, wave, 0.0, heading) / slope - 1.0);
      if (first_heave_error < 0.0) first_heave_error = heave_error;
      if (first_pitch_error < 0.0) first_pitch_error = pitch_error;
    }
    // 300 s waves (140 km long) are far closer to the limits than 30 s waves
    CHECK(heave_error < 0.005);
    CHECK(pitch_error < 0.005);
    CHECK(heave_error < first_heave_error);
    CHECK(pitch_error < first_pitch_error);
  }
}

TEST_CASE("with the effective wave slope a ship in long beam waves follows the slope") {
  SeakeepingParams kcs;
  kcs.roll_excitation = RollExcitation::kEffectiveWaveSlope;
  const double beam_heading = kPi / 2.0;  // waves from the north, ship heading east
  const WaveComponent long_wave{1.0, kTwoPi / 300.0, 0.0, 0.0};
  const double slope = wave_number_radpm(long_wave.frequency_radps);
  CHECK(steady_roll_amplitude_rad(kcs, long_wave, 0.0, beam_heading) ==
        doctest::Approx(slope).epsilon(0.01));
  // at resonance the slope is amplified by about 1 / (2 zeta)
  const WaveComponent resonant{1.0, kTwoPi / kcs.roll_natural_period_s, 0.0, 0.0};
  const double zeta = roll_oscillator(kcs).damping_ratio;
  const double k = wave_number_radpm(resonant.frequency_radps);
  const double quasi_static = k * std::exp(-0.5 * k * kcs.draught_m);
  const double resonant_roll = steady_roll_amplitude_rad(kcs, resonant, 0.0, beam_heading);
  CHECK(resonant_roll == doctest::Approx(quasi_static / (2.0 * zeta)).epsilon(0.02));
  // the Haskind form hardly rolls there: its damping fit vanishes at low frequency
  SeakeepingParams haskind = kcs;
  haskind.roll_excitation = RollExcitation::kHaskind;
  CHECK(steady_roll_amplitude_rad(haskind, resonant, 0.0, beam_heading) < 0.01 * resonant_roll);
  // and the time domain settles on it, rolling to port when the slope falls to port
  const WaveField wave = regular_wave(0.5, kcs.roll_natural_period_s, 0.0);
  const SeakeepingExcitation excitation = seakeeping_excitation(kcs, wave, 0.0, beam_heading);
  const Peaks peaks = settled_peaks(excitation, 3000.0, 300.0, 0.05);
  CHECK(peaks.roll_rad == doctest::Approx(0.5 * resonant_roll).epsilon(kAmplitudeTolerance));
}

TEST_CASE("in long waves heave follows the surface and roll the sign of its slope") {
  SeakeepingParams kcs;
  kcs.roll_excitation = RollExcitation::kEffectiveWaveSlope;
  // waves from the north on a ship at rest heading east (starboard is south), 200 s period:
  // eta = cos(omega t + k north), a crest at midship at every whole period
  const double period_s = 200.0;
  WaveField wave;
  wave.components[0] = WaveComponent{1.0, kTwoPi / period_s, 0.0, 0.0};
  wave.count = 1;
  const SeakeepingExcitation excitation = seakeeping_excitation(kcs, wave, 0.0, kPi / 2.0);
  SeakeepingState s;
  const double dt = 0.05;
  const int steps_per_period = static_cast<int>(std::lround(period_s / dt));
  for (int i = 0; i < 20 * steps_per_period; ++i) s = rk4_step(excitation, s, i * dt, dt);
  // a crest at midship lifts the ship (z is down positive)
  CHECK(s.z_m < -0.95);
  // a quarter period later eta = -sin(k north): the surface falls to the north, i.e. to port,
  // and the ship heels to port (roll negative) by about the slope k
  for (int i = 0; i < steps_per_period / 4; ++i) {
    s = rk4_step(excitation, s, (20 * steps_per_period + i) * dt, dt);
  }
  const double slope = wave_number_radpm(kTwoPi / period_s);
  CHECK(s.phi_rad < -0.9 * slope);
  CHECK(s.phi_rad > -1.1 * slope);
  // heading north into the same waves, the surface then falls towards the bow: bow down
  const SeakeepingExcitation head = seakeeping_excitation(kcs, wave, 0.0, 0.0);
  SeakeepingState p;
  for (int i = 0; i < 20 * steps_per_period + steps_per_period / 4; ++i) {
    p = rk4_step(head, p, i * dt, dt);
  }
  CHECK(p.theta_rad < -0.9 * slope);
  CHECK(p.theta_rad > -1.1 * slope);
  CHECK(std::abs(p.phi_rad) < 1e-12);
}

TEST_CASE("short waves barely move a long ship and head seas pitch more than beam seas") {
  const SeakeepingParams kcs;
  const WaveComponent short_wave{1.0, kTwoPi / 5.0, 0.0, 0.0};  // 39 m waves, L = 230 m
  CHECK(steady_heave_amplitude_m(kcs, short_wave, 0.0, 0.0) < 0.1);
  const WaveComponent wave{1.0, kTwoPi / 12.0, 0.0, 0.0};
  const double head = steady_pitch_amplitude_rad(kcs, wave, 5.0, 0.0);
  const double beam = steady_pitch_amplitude_rad(kcs, wave, 5.0, kPi / 2.0);
  CHECK(head > 10.0 * beam);
  CHECK(steady_roll_amplitude_rad(kcs, wave, 5.0, kPi / 2.0) >
        steady_roll_amplitude_rad(kcs, wave, 5.0, deg_to_rad(10.0)));
}

TEST_CASE("a long-crested irregular sea drives each mode with every component") {
  const SeakeepingParams kcs;
  const WaveField sea = irregular_sea(3.0, 11.0, deg_to_rad(40.0), SpectrumShape{}, 32, 5);
  const SeakeepingExcitation excitation = seakeeping_excitation(kcs, sea, 6.0, 0.0);
  REQUIRE(excitation.count == 32);
  // expected steady variance: sum of the component responses squared over 2
  double heave_variance = 0.0;
  for (std::size_t i = 0; i < sea.count; ++i) {
    const double a = steady_heave_amplitude_m(kcs, sea.components[i], 6.0, 0.0);
    heave_variance += 0.5 * a * a;
  }
  SeakeepingState s;
  double t = 0.0;
  const double dt = 0.05;
  double sum2 = 0.0;
  int samples = 0;
  while (t < 6000.0) {
    s = rk4_step(excitation, s, t, dt);
    t += dt;
    if (t > 300.0) {
      sum2 += s.z_m * s.z_m;
      ++samples;
    }
  }
  CHECK(sum2 / samples == doctest::Approx(heave_variance).epsilon(0.1));
}

TEST_CASE("the one-call derivative equals the excitation path and depends on position") {
  const SeakeepingParams kcs;
  const WaveField sea = irregular_sea(2.0, 9.0, 0.7, SpectrumShape{}, 16, 3);
  SeakeepingState s;
  s.z_m = 0.2;
  s.p_radps = -0.01;
  const SeakeepingExcitation e = seakeeping_excitation(kcs, sea, 4.0, 2.0);
  const SeakeepingState a = seakeeping_derivatives(e, s, 150.0, -80.0, 42.0);
  const SeakeepingState b = seakeeping_derivatives(kcs, s, 4.0, 2.0, 150.0, -80.0, sea, 42.0);
  CHECK(a.z_m == b.z_m);
  CHECK(a.w_mps == b.w_mps);
  CHECK(a.p_radps == b.p_radps);
  CHECK(a.q_radps == b.q_radps);
  // the wave phase moves with the position
  const SeakeepingState c = seakeeping_derivatives(e, s, 170.0, -80.0, 42.0);
  CHECK(c.w_mps != a.w_mps);
}

TEST_CASE("an excitation stays current for small changes of speed and heading only") {
  const SeakeepingParams kcs;
  const SeakeepingExcitation e =
      seakeeping_excitation(kcs, regular_wave(1.0, 9.0, 0.0), 5.0, deg_to_rad(359.95));
  CHECK(seakeeping_excitation_is_current(e, 5.0, deg_to_rad(359.95)));
  CHECK(seakeeping_excitation_is_current(e, 5.01, deg_to_rad(0.1)));
  CHECK_FALSE(seakeeping_excitation_is_current(e, 5.1, deg_to_rad(359.95)));
  CHECK_FALSE(seakeeping_excitation_is_current(e, 5.0, deg_to_rad(1.0)));
}

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// the first term whose numbers differ from b's in any bit, or -1 (also for a count or
// oscillator that differs: -2)
int first_different_term(const SeakeepingExcitation& a, const SeakeepingExcitation& b) {
  if (a.count != b.count || !same_bits(a.heave.damping_ratio, b.heave.damping_ratio) ||
      !same_bits(a.roll.damping_ratio, b.roll.damping_ratio) ||
      !same_bits(a.roll.natural_frequency_radps, b.roll.natural_frequency_radps)) {
    return -2;
  }
  for (std::size_t i = 0; i < a.count; ++i) {
    const SeakeepingExcitation::Term& x = a.terms[i];
    const SeakeepingExcitation::Term& y = b.terms[i];
    const double xs[] = {x.frequency_radps, x.k_north_radpm, x.k_east_radpm, x.phase_rad,
                         x.heave_cos_m, x.heave_sin_m, x.pitch_cos_rad, x.pitch_sin_rad,
                         x.roll_cos_rad, x.roll_sin_rad};
    const double ys[] = {y.frequency_radps, y.k_north_radpm, y.k_east_radpm, y.phase_rad,
                         y.heave_cos_m, y.heave_sin_m, y.pitch_cos_rad, y.pitch_sin_rad,
                         y.roll_cos_rad, y.roll_sin_rad};
    if (std::memcmp(xs, ys, sizeof xs) != 0) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

TEST_CASE("an excitation built again in place has the bits of a fresh one") {
  const SeakeepingParams kcs;
  SeakeepingParams deeper = kcs;
  deeper.draught_m = 11.5;
  const WaveField sea = irregular_sea(2.0, 9.0, 0.4, SpectrumShape{}, 24, 5);
  const WaveField swell = regular_wave(1.0, 12.0, 2.0);
  SeakeepingExcitation reused;
  // a turn, then another ship model, a smaller sea and the larger one again
  struct Build {
    const SeakeepingParams* params;
    const WaveField* waves;
    double speed_mps;
    double heading_rad;
  };
  const Build builds[] = {{&kcs, &sea, 6.0, 0.1},     {&kcs, &sea, 6.0, 0.104},
                          {&kcs, &sea, 5.9, 0.3},     {&deeper, &sea, 5.9, 0.3},
                          {&deeper, &swell, 5.0, 1.0}, {&deeper, &sea, 5.0, 1.0},
                          {&kcs, &swell, 4.0, 2.0},   {&kcs, &sea, 4.0, 2.5}};
  for (const Build& b : builds) {
    CAPTURE(b.heading_rad);
    build_seakeeping_excitation(reused, *b.params, *b.waves, b.speed_mps, b.heading_rad);
    const SeakeepingExcitation fresh =
        seakeeping_excitation(*b.params, *b.waves, b.speed_mps, b.heading_rad);
    CHECK(first_different_term(reused, fresh) == -1);
  }
}
