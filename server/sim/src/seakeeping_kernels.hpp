#pragma once
/// \file seakeeping_kernels.hpp
/// Internal: the wave phases and the heave, pitch and roll rates of seakeeping.hpp written once
/// for one ship (double, one SeakeepingExcitation) and for several side by side (the lanes,
/// excitations with the same number of terms), as the force kernels are (lanes.hpp). The public
/// functions of seakeeping.hpp call the double forms; step_pair() and step_four() the lanes'.

#include <array>
#include <cstddef>
#include <type_traits>

#include "fast_math.hpp"
#include "lanes.hpp"
#include "lastmile/sim/seakeeping.hpp"

namespace lastmile::sim::detail {

/// Heave, pitch and roll on each lane (see SeakeepingState).
template <class T>
struct LaneSeakeepingState {
  T z_m = 0.0;
  T w_mps = 0.0;
  T phi_rad = 0.0;
  T p_radps = 0.0;
  T theta_rad = 0.0;
  T q_radps = 0.0;
};

/// The seakeeping state type for double (SeakeepingState) and for the lanes.
template <class T>
using SeakeepingOf = std::conditional_t<kLanes<T>, LaneSeakeepingState<T>, SeakeepingState>;

/// N ships' SeakeepingStates, ship i in lane i.
template <std::size_t N>
[[gnu::always_inline]] inline LaneSeakeepingState<Lanes<N>> zip(
    const std::array<const SeakeepingState*, N>& s) {
  using S = SeakeepingState;
  return {gather(s, &S::z_m),     gather(s, &S::w_mps),     gather(s, &S::phi_rad),
          gather(s, &S::p_radps), gather(s, &S::theta_rad), gather(s, &S::q_radps)};
}

/// Lane `lane` of a LaneSeakeepingState.
template <class T>
[[gnu::always_inline]] inline SeakeepingState lane_of(const LaneSeakeepingState<T>& s,
                                                      std::size_t lane) {
  return {s.z_m[lane],     s.w_mps[lane],     s.phi_rad[lane],
          s.p_radps[lane], s.theta_rad[lane], s.q_radps[lane]};
}

/// The cosines and sines of each term's phase, on each lane (see WavePhases).
template <std::size_t N>
struct LaneWavePhases {
  Lanes<N> cos[kMaxWaveComponents];
  Lanes<N> sin[kMaxWaveComponents];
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

/// N ships' excitations with the same number of terms, ship i in lane i.
template <std::size_t N>
struct LaneExcitations {
  std::array<const SeakeepingExcitation*, N> e;
  [[gnu::always_inline]] std::size_t count() const { return e[0]->count; }
  [[gnu::always_inline]] Lanes<N> term(std::size_t i,
                                       double SeakeepingExcitation::Term::*field) const {
    std::array<const SeakeepingExcitation::Term*, N> terms;
    for (std::size_t lane = 0; lane < N; ++lane) terms[lane] = &e[lane]->terms[i];
    return gather(terms, field);
  }
  [[gnu::always_inline]] Lanes<N> oscillator(SeakeepingOscillator SeakeepingExcitation::*which,
                                             double SeakeepingOscillator::*field) const {
    return gather(members(e, which), field);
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
