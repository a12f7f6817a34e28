#pragma once
/// \file seakeeping_kernels.hpp
/// Internal: the wave phases and the heave, pitch and roll rates of seakeeping.hpp written once
/// for one ship (double, one SeakeepingExcitation) and for two side by side (Lanes2, two
/// excitations with the same number of terms), as the force kernels are (lanes.hpp). The public
/// functions of seakeeping.hpp call the double forms; step_pair() the lanes'.

#include <cstddef>
#include <type_traits>

#include "fast_math.hpp"
#include "lanes.hpp"
#include "lastmile/sim/seakeeping.hpp"

namespace lastmile::sim::detail {

/// Heave, pitch and roll on each lane (see SeakeepingState).
struct LaneSeakeepingState {
  Lanes2 z_m = 0.0;
  Lanes2 w_mps = 0.0;
  Lanes2 phi_rad = 0.0;
  Lanes2 p_radps = 0.0;
  Lanes2 theta_rad = 0.0;
  Lanes2 q_radps = 0.0;
};

/// The seakeeping state type for double (SeakeepingState) and for Lanes2.
template <class T>
using SeakeepingOf =
    std::conditional_t<std::is_same_v<T, Lanes2>, LaneSeakeepingState, SeakeepingState>;

/// Two ships' SeakeepingStates, one per lane.
inline LaneSeakeepingState zip(const SeakeepingState& a, const SeakeepingState& b) {
  return {{a.z_m, b.z_m},         {a.w_mps, b.w_mps},         {a.phi_rad, b.phi_rad},
          {a.p_radps, b.p_radps}, {a.theta_rad, b.theta_rad}, {a.q_radps, b.q_radps}};
}

/// Lane `lane` of a LaneSeakeepingState.
inline SeakeepingState lane_of(const LaneSeakeepingState& s, int lane) {
  return {s.z_m[lane],     s.w_mps[lane],     s.phi_rad[lane],
          s.p_radps[lane], s.theta_rad[lane], s.q_radps[lane]};
}

/// The cosines and sines of each term's phase, on each lane (see WavePhases).
struct LaneWavePhases {
  Lanes2 cos[kMaxWaveComponents];
  Lanes2 sin[kMaxWaveComponents];
};

/// One ship's excitation, term by term, for the kernels below.
struct OneExcitation {
  const SeakeepingExcitation& e;
  [[gnu::always_inline]] std::size_t count() const { return e.count; }
  [[gnu::always_inline]] double term(std::size_t i,
                                     double SeakeepingExcitation::Term::*field) const {
    return e.terms[i].*field;
  }
  [[gnu::always_inline]] double oscillator(SeakeepingOscillator SeakeepingExcitation::*which,
                                           double SeakeepingOscillator::*field) const {
    return (e.*which).*field;
  }
};

/// Two ships' excitations with the same number of terms, one per lane.
struct TwoExcitations {
  const SeakeepingExcitation& a;
  const SeakeepingExcitation& b;
  [[gnu::always_inline]] std::size_t count() const { return a.count; }
  [[gnu::always_inline]] Lanes2 term(std::size_t i,
                                     double SeakeepingExcitation::Term::*field) const {
    return {a.terms[i].*field, b.terms[i].*field};
  }
  [[gnu::always_inline]] Lanes2 oscillator(SeakeepingOscillator SeakeepingExcitation::*which,
                                           double SeakeepingOscillator::*field) const {
    return {(a.*which).*field, (b.*which).*field};
  }
};

/// advance_wave_phases(): the phases base_cos, base_sin of each term moved on by d_north_m,
/// d_east_m [m] and d_time_s [s] into out_cos, out_sin.
template <class T, class X>
[[gnu::always_inline]] inline void advance_phases(const X& excitation, const T* base_cos,
                                                  const T* base_sin, T d_north_m, T d_east_m,
                                                  T d_time_s, T* out_cos, T* out_sin) {
  using Term = SeakeepingExcitation::Term;
  for (std::size_t i = 0; i < excitation.count(); ++i) {
    const T change_rad = excitation.term(i, &Term::frequency_radps) * d_time_s +
                         excitation.term(i, &Term::k_north_radpm) * d_north_m +
                         excitation.term(i, &Term::k_east_radpm) * d_east_m;
    const BasicSinCos<T> moved = rotate(BasicSinCos<T>{base_sin[i], base_cos[i]}, change_rad);
    out_cos[i] = moved.cos;
    out_sin[i] = moved.sin;
  }
}

/// seakeeping_derivatives() at the terms' phases cos, sin.
template <class T, class X>
[[gnu::always_inline]] inline SeakeepingOf<T> seakeeping_rates_at(const X& excitation,
                                                                  const SeakeepingOf<T>& state,
                                                                  const T* cos, const T* sin) {
  using Term = SeakeepingExcitation::Term;
  // sum of the component forcings (linear superposition), each at its own encounter phase
  T heave_m = 0.0;
  T pitch_rad = 0.0;
  T roll_rad = 0.0;
  for (std::size_t i = 0; i < excitation.count(); ++i) {
    const T c = cos[i];
    const T s = sin[i];
    heave_m += excitation.term(i, &Term::heave_cos_m) * c + excitation.term(i, &Term::heave_sin_m) * s;
    pitch_rad +=
        excitation.term(i, &Term::pitch_cos_rad) * c + excitation.term(i, &Term::pitch_sin_rad) * s;
    roll_rad +=
        excitation.term(i, &Term::roll_cos_rad) * c + excitation.term(i, &Term::roll_sin_rad) * s;
  }
  // x'' = wn^2 (f - x) - 2 zeta wn x' (seed eq. 23-25 divided by their stiffness)
  const auto acceleration = [&](SeakeepingOscillator SeakeepingExcitation::*which, T force, T x,
                                T rate) __attribute__((always_inline)) {
    const T wn = excitation.oscillator(which, &SeakeepingOscillator::natural_frequency_radps);
    const T zeta = excitation.oscillator(which, &SeakeepingOscillator::damping_ratio);
    return wn * wn * (force - x) - 2.0 * zeta * wn * rate;
  };
  SeakeepingOf<T> dot;
  dot.z_m = state.w_mps;
  dot.w_mps = acceleration(&SeakeepingExcitation::heave, heave_m, state.z_m, state.w_mps);
  dot.phi_rad = state.p_radps;
  dot.p_radps = acceleration(&SeakeepingExcitation::roll, roll_rad, state.phi_rad, state.p_radps);
  dot.theta_rad = state.q_radps;
  dot.q_radps =
      acceleration(&SeakeepingExcitation::pitch, pitch_rad, state.theta_rad, state.q_radps);
  return dot;
}

}  // namespace lastmile::sim::detail
