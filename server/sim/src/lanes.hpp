#pragma once
/// \file lanes.hpp
/// Internal: two doubles side by side (one SSE2 register on x86-64), so that one copy of the
/// model's stage arithmetic steps two ships at once (step_pair()). Every operation is the
/// IEEE operation of double on each lane, in the order the source gives: a lane's result is the
/// same, bit for bit, as the scalar code's (the library fuses no multiply-adds:
/// -ffp-contract=off). The helpers below (select(), sqrt_of(), ...) have double overloads too,
/// so that the force kernels are written once for both, and a kernel's rare branches (rest,
/// astern, calm air) are taken in place by the scalar code and only noted by the lanes
/// (LaneFallback), whose caller then steps both ships with the scalar code instead.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lastmile::sim::detail {

/// A lane-wise comparison result: all bits set where true.
struct Mask2 {
  using Bits = std::int64_t __attribute__((vector_size(16)));
  Bits bits;
  friend Mask2 operator!(Mask2 m) { return {~m.bits}; }
};

/// True where any lane is true.
[[gnu::always_inline]] inline bool any(Mask2 m) { return (m.bits[0] | m.bits[1]) != 0; }

/// Two doubles, lane 0 and lane 1; a double converts to both lanes.
struct Lanes2 {
  using Raw = double __attribute__((vector_size(16)));
  Raw raw;
  Lanes2() = default;  // uninitialised, as a double (the kernels' structs give their zeros)
  Lanes2(double x) : raw{x, x} {}  // NOLINT: a constant broadcasts to both lanes
  Lanes2(double lane0, double lane1) : raw{lane0, lane1} {}
  explicit Lanes2(Raw r) : raw(r) {}
  double operator[](int lane) const { return raw[lane]; }
  friend Lanes2 operator+(Lanes2 a, Lanes2 b) { return Lanes2(a.raw + b.raw); }
  friend Lanes2 operator-(Lanes2 a, Lanes2 b) { return Lanes2(a.raw - b.raw); }
  friend Lanes2 operator*(Lanes2 a, Lanes2 b) { return Lanes2(a.raw * b.raw); }
  friend Lanes2 operator/(Lanes2 a, Lanes2 b) { return Lanes2(a.raw / b.raw); }
  friend Lanes2 operator-(Lanes2 a) { return Lanes2(-a.raw); }
  Lanes2& operator+=(Lanes2 b) { raw += b.raw; return *this; }
  Lanes2& operator-=(Lanes2 b) { raw -= b.raw; return *this; }
  friend Mask2 operator<(Lanes2 a, Lanes2 b) { return {a.raw < b.raw}; }
  friend Mask2 operator>(Lanes2 a, Lanes2 b) { return {a.raw > b.raw}; }
  friend Mask2 operator<=(Lanes2 a, Lanes2 b) { return {a.raw <= b.raw}; }
  friend Mask2 operator>=(Lanes2 a, Lanes2 b) { return {a.raw >= b.raw}; }
  friend Mask2 operator==(Lanes2 a, Lanes2 b) { return {a.raw == b.raw}; }
  friend Mask2 operator!=(Lanes2 a, Lanes2 b) { return {a.raw != b.raw}; }
};

/// True for the lane type (false for double).
template <class T>
inline constexpr bool kLanes = std::is_same_v<T, Lanes2>;

/// a where m, else b.
[[gnu::always_inline]] inline double select(bool m, double a, double b) { return m ? a : b; }
[[gnu::always_inline]] inline Lanes2 select(Mask2 m, Lanes2 a, Lanes2 b) {
  return Lanes2(m.bits ? a.raw : b.raw);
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

/// |x| (the sign bit cleared, as std::abs).
[[gnu::always_inline]] inline double abs_of(double x) { return std::abs(x); }
[[gnu::always_inline]] inline Lanes2 abs_of(Lanes2 x) {
  const Mask2::Bits magnitude = reinterpret_cast<Mask2::Bits>(x.raw) & INT64_MAX;
  return Lanes2(reinterpret_cast<Lanes2::Raw>(magnitude));
}

/// The magnitude of x with the sign of s (as std::copysign).
[[gnu::always_inline]] inline double copysign_of(double x, double s) {
  return std::copysign(x, s);
}
[[gnu::always_inline]] inline Lanes2 copysign_of(Lanes2 x, Lanes2 s) {
  const Mask2::Bits magnitude = reinterpret_cast<Mask2::Bits>(x.raw) & INT64_MAX;
  const Mask2::Bits sign = reinterpret_cast<Mask2::Bits>(s.raw) & INT64_MIN;
  return Lanes2(reinterpret_cast<Lanes2::Raw>(magnitude | sign));
}

/// x clamped to [lo, hi] (as std::clamp: lo where x < lo, hi where hi < x).
[[gnu::always_inline]] inline double clamp_of(double x, double lo, double hi) {
  return std::clamp(x, lo, hi);
}
[[gnu::always_inline]] inline Lanes2 clamp_of(Lanes2 x, Lanes2 lo, Lanes2 hi) {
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
[[gnu::always_inline]] inline bool rare(Mask2 c, LaneFallback& f) {
  if (any(c)) f.taken = true;
  return false;
}

}  // namespace lastmile::sim::detail
