#pragma once
/// \file lanes.hpp
/// Internal: two or four doubles side by side (one SSE2 or AVX register on x86-64), so that one
/// copy of the model's stage arithmetic steps two ships at once (step_pair()) or four
/// (step_four()). Every operation is the IEEE operation of double on each lane, in the order
/// the source gives: a lane's result is the same, bit for bit, as the scalar code's (the library
/// fuses no multiply-adds: -ffp-contract=off). The helpers below (select(), sqrt_of(), ...) have
/// double overloads too, so that the force kernels are written once for all, and a kernel's rare
/// branches (rest, astern, calm air) are taken in place by the scalar code and only noted by the
/// lanes (LaneFallback), whose caller then steps the ships with the scalar code instead.
/// Reading single lanes back out of a vector the stages have just written costs more than it
/// looks: with each stage's rudder angle read lane by lane from the stage state, step_four() ran
/// a fifth slower here, so the lanes' caller works the stages' angles out before the stages.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lastmile::sim::detail {

/// The vector types of N lanes: N doubles, and N 64-bit masks (GCC vector extensions).
template <std::size_t N>
struct LaneVectors;
template <>
struct LaneVectors<2> {
  using Raw = double __attribute__((vector_size(16)));
  using Bits = std::int64_t __attribute__((vector_size(16)));
};
template <>
struct LaneVectors<4> {
  using Raw = double __attribute__((vector_size(32)));
  using Bits = std::int64_t __attribute__((vector_size(32)));
};

/// A lane-wise comparison result: all bits set where true.
template <std::size_t N>
struct Mask {
  using Bits = typename LaneVectors<N>::Bits;
  Bits bits;
  friend Mask operator!(Mask m) { return {~m.bits}; }
};
using Mask2 = Mask<2>;
using Mask4 = Mask<4>;

/// True where any lane is true (the lanes' sign bits, as one SSE2 instruction gathers them).
[[gnu::always_inline]] inline bool any(Mask2 m) {
#if defined(__SSE2__)
  return _mm_movemask_pd(reinterpret_cast<__m128d>(m.bits)) != 0;
#else
  return (m.bits[0] | m.bits[1]) != 0;
#endif
}
[[gnu::always_inline]] inline bool any(Mask4 m) {
  return any(Mask2{__builtin_shufflevector(m.bits, m.bits, 0, 1) |
                   __builtin_shufflevector(m.bits, m.bits, 2, 3)});
}

/// N doubles, lane 0 to lane N - 1; a double converts to every lane. Two lanes are one SSE2
/// register; four are one AVX register where the code is compiled for AVX2 (step_four()), and
/// two SSE2 registers elsewhere.
template <std::size_t N>
struct Lanes {
  using Raw = typename LaneVectors<N>::Raw;
  Raw raw;
  Lanes() = default;  // uninitialised, as a double (the kernels' structs give their zeros)
  Lanes(double x) : raw(splat(x, std::make_index_sequence<N>())) {}  // NOLINT: to every lane
  template <class... D>
    requires(sizeof...(D) == N && N > 1)
  Lanes(D... lane) : raw{static_cast<double>(lane)...} {}  // NOLINT: one double per lane
  explicit Lanes(Raw r) : raw(r) {}
  double operator[](std::size_t lane) const { return raw[lane]; }
  friend Lanes operator+(Lanes a, Lanes b) { return Lanes(a.raw + b.raw); }
  friend Lanes operator-(Lanes a, Lanes b) { return Lanes(a.raw - b.raw); }
  friend Lanes operator*(Lanes a, Lanes b) { return Lanes(a.raw * b.raw); }
  friend Lanes operator/(Lanes a, Lanes b) { return Lanes(a.raw / b.raw); }
  friend Lanes operator-(Lanes a) { return Lanes(-a.raw); }
  Lanes& operator+=(Lanes b) { raw += b.raw; return *this; }
  Lanes& operator-=(Lanes b) { raw -= b.raw; return *this; }
  friend Mask<N> operator<(Lanes a, Lanes b) { return {a.raw < b.raw}; }
  friend Mask<N> operator>(Lanes a, Lanes b) { return {a.raw > b.raw}; }
  friend Mask<N> operator<=(Lanes a, Lanes b) { return {a.raw <= b.raw}; }
  friend Mask<N> operator>=(Lanes a, Lanes b) { return {a.raw >= b.raw}; }
  friend Mask<N> operator==(Lanes a, Lanes b) { return {a.raw == b.raw}; }
  friend Mask<N> operator!=(Lanes a, Lanes b) { return {a.raw != b.raw}; }

 private:
  // x on every lane, as it is (not 0 + x, which would turn -0 into +0)
  template <std::size_t... I>
  static Raw splat(double x, std::index_sequence<I...>) {
    return Raw{(static_cast<void>(I), x)...};
  }
};
using Lanes2 = Lanes<2>;
using Lanes4 = Lanes<4>;

/// True for the lane types (false for double).
template <class T>
inline constexpr bool kLanes = false;
template <std::size_t N>
inline constexpr bool kLanes<Lanes<N>> = true;

/// Lanes `first` and `first + 1` of four.
[[gnu::always_inline]] inline Lanes2 half_of(Lanes4 x, std::size_t first) {
  return first == 0 ? Lanes2(__builtin_shufflevector(x.raw, x.raw, 0, 1))
                    : Lanes2(__builtin_shufflevector(x.raw, x.raw, 2, 3));
}
/// Four lanes from two halves.
[[gnu::always_inline]] inline Lanes4 join(Lanes2 low, Lanes2 high) {
  return Lanes4(__builtin_shufflevector(low.raw, high.raw, 0, 1, 2, 3));
}

/// The lanes of field `field` of N ships' `S`s, ship i in lane i.
template <class S, std::size_t N, std::size_t... I>
[[gnu::always_inline]] inline Lanes<N> gather(const std::array<const S*, N>& ships,
                                              double S::*field, std::index_sequence<I...>) {
  return Lanes<N>(ships[I]->*field...);
}
template <std::size_t N, class S>
[[gnu::always_inline]] inline Lanes<N> gather(const std::array<const S*, N>& ships,
                                              double S::*field) {
  return gather(ships, field, std::make_index_sequence<N>());
}

/// The members `member` of N ships' `S`s, for gather() of their fields.
template <std::size_t N, class S, class M>
[[gnu::always_inline]] inline std::array<const M*, N> members(
    const std::array<const S*, N>& ships, M S::*member) {
  std::array<const M*, N> out;
  for (std::size_t lane = 0; lane < N; ++lane) out[lane] = &(ships[lane]->*member);
  return out;
}

/// a where m, else b.
[[gnu::always_inline]] inline double select(bool m, double a, double b) { return m ? a : b; }
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> select(Mask<N> m, std::type_identity_t<Lanes<N>> a,
                                              std::type_identity_t<Lanes<N>> b) {
  return Lanes<N>(m.bits ? a.raw : b.raw);
}

/// Square root (IEEE, correctly rounded on each lane).
[[gnu::always_inline]] inline double sqrt_of(double x) { return std::sqrt(x); }
[[gnu::always_inline]] inline Lanes2 sqrt_of(Lanes2 x) {
#if defined(__SSE2__)
  return Lanes2(reinterpret_cast<Lanes2::Raw>(_mm_sqrt_pd(reinterpret_cast<__m128d>(x.raw))));
#else
  return {std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
/// Four lanes as two halves: the SSE2 instruction, which code for any x86-64 may hold (a
/// 256-bit square root needs AVX enabled where it is written, not only where it is inlined).
[[gnu::always_inline]] inline Lanes4 sqrt_of(Lanes4 x) {
  return join(sqrt_of(half_of(x, 0)), sqrt_of(half_of(x, 2)));
}

/// |x| (the sign bit cleared, as std::abs).
[[gnu::always_inline]] inline double abs_of(double x) { return std::abs(x); }
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> abs_of(Lanes<N> x) {
  using Bits = typename Mask<N>::Bits;
  const Bits magnitude = reinterpret_cast<Bits>(x.raw) & INT64_MAX;
  return Lanes<N>(reinterpret_cast<typename Lanes<N>::Raw>(magnitude));
}

/// The magnitude of x with the sign of s (as std::copysign).
[[gnu::always_inline]] inline double copysign_of(double x, double s) {
  return std::copysign(x, s);
}
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> copysign_of(Lanes<N> x,
                                                   std::type_identity_t<Lanes<N>> s) {
  using Bits = typename Mask<N>::Bits;
  const Bits magnitude = reinterpret_cast<Bits>(x.raw) & INT64_MAX;
  const Bits sign = reinterpret_cast<Bits>(s.raw) & INT64_MIN;
  return Lanes<N>(reinterpret_cast<typename Lanes<N>::Raw>(magnitude | sign));
}

/// x clamped to [lo, hi] (as std::clamp: lo where x < lo, hi where hi < x).
[[gnu::always_inline]] inline double clamp_of(double x, double lo, double hi) {
  return std::clamp(x, lo, hi);
}
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> clamp_of(Lanes<N> x, std::type_identity_t<Lanes<N>> lo,
                                                std::type_identity_t<Lanes<N>> hi) {
  return select(x < lo, lo, select(hi < x, hi, x));
}

/// The scalar code's rare branches: taken in place (rare() says whether).
struct NoFallback {};
/// The lanes' rare branches: not taken, only noted; the caller discards the lanes' results and
/// steps each ship with the scalar code where `taken`.
struct LaneFallback {
  bool taken = false;
};

/// Whether the scalar code takes a rare branch (c).
[[gnu::always_inline]] inline bool rare(bool c, NoFallback&) { return c; }
/// Never for the lanes, which note it instead where any lane would.
template <std::size_t N>
[[gnu::always_inline]] inline bool rare(Mask<N> c, LaneFallback& f) {
  if (any(c)) f.taken = true;
  return false;
}

}  // namespace lastmile::sim::detail
