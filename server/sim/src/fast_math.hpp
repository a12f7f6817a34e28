#pragma once
/// \file fast_math.hpp
/// Internal: sine and cosine for the hot path of the model, without libm calls where the
/// argument is known to be small. Deterministic (plain arithmetic, same result everywhere).

#include <bit>
#include <cmath>
#include <cstdint>

#include "lanes.hpp"

namespace lastmile::sim::detail {

/// Sine and cosine of one angle (of one angle per lane for the lanes).
template <class T>
struct BasicSinCos {
  T sin = 0.0;
  T cos = 1.0;
};
using SinCos = BasicSinCos<double>;

/// Largest |x| [rad] for which sin_cos() uses its series (error below 1e-13 there).
inline constexpr double kSeriesLimit_rad = 1.6;

/// sin and cos of x [rad]: Taylor series to x^17 / x^18 for |x| <= kSeriesLimit_rad (rudder
/// angles, drift angles, heading increments within a step), libm beyond.
inline SinCos sin_cos(double x) {
  if (std::abs(x) > kSeriesLimit_rad) return {std::sin(x), std::cos(x)};
  const double x2 = x * x;
  // Horner form of the series with coefficients (-1)^k / (2k+1)! and (-1)^k / (2k)!
  const double s =
      1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 +
      x2 * (-1.0 / 39916800.0 + x2 * (1.0 / 6227020800.0 + x2 * (-1.0 / 1307674368000.0 +
      x2 * (1.0 / 355687428096000.0))))))));
  const double c =
      1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 +
      x2 * (-1.0 / 3628800.0 + x2 * (1.0 / 479001600.0 + x2 * (-1.0 / 87178291200.0 +
      x2 * (1.0 / 20922789888000.0 + x2 * (-1.0 / 6402373705728000.0)))))))));
  return {x * s, c};
}

/// Largest |x| [rad] for which sin_cos() uses the short series (error below 1e-12 there).
inline constexpr double kShortSeriesLimit_rad = 0.8;
/// Largest |h| [rad] for which rotate() uses its short series: the first terms it leaves out,
/// h^11 / 11! and h^12 / 12!, are below 6e-16 there (kIncrementMaxError). A wave component's
/// phase moves at a stage by its encounter frequency times the time since the step's start (a
/// whole step at the last): up to 0.2 rad the lanes keep it in the series, with no sine and
/// cosine of their own for each lane.
inline constexpr double kIncrementLimit_rad = 0.2;
/// Largest difference between sin_cos_increment() and std::sin, std::cos for |h| up to
/// kIncrementLimit_rad (checked in the tests).
inline constexpr double kIncrementMaxError = 1e-15;

/// sin and cos of x [rad], the short series to x^13 / x^14 when |x| <= kShortSeriesLimit_rad
/// (the usual rudder angles), sin_cos() otherwise.
[[gnu::always_inline]]
inline SinCos sin_cos_rudder(double x) {
  if (std::abs(x) > kShortSeriesLimit_rad) return sin_cos(x);
  const double x2 = x * x;
  const double s = 1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 +
                   x2 * (1.0 / 362880.0 + x2 * (-1.0 / 39916800.0 + x2 / 6227020800.0)))));
  const double c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 +
                   x2 * (-1.0 / 3628800.0 + x2 * (1.0 / 479001600.0 - x2 / 87178291200.0))))));
  return {x * s, c};
}

/// sin and cos of a small h, |h| <= kIncrementLimit_rad: series to h^9 / h^10.
template <class T>
[[gnu::always_inline]] inline BasicSinCos<T> sin_cos_increment(T h) {
  const T h2 = h * h;
  BasicSinCos<T> d;
  d.sin = h * (1.0 + h2 * (-1.0 / 6.0 + h2 * (1.0 / 120.0 + h2 * (-1.0 / 5040.0 +
          h2 / 362880.0))));
  d.cos = 1.0 + h2 * (-0.5 + h2 * (1.0 / 24.0 + h2 * (-1.0 / 720.0 + h2 * (1.0 / 40320.0 -
          h2 / 3628800.0))));
  return d;
}

/// sin and cos of (a + h) from those of a and the increment's d (angle addition).
template <class T>
[[gnu::always_inline]] inline BasicSinCos<T> add_angle(const BasicSinCos<T>& a,
                                                       const BasicSinCos<T>& d) {
  return {a.sin * d.cos + a.cos * d.sin, a.cos * d.cos - a.sin * d.sin};
}

/// sin and cos of (a + h) from those of a and a small h (angle addition).
[[gnu::always_inline]]
inline SinCos rotate(const SinCos& a, double h) {
  if (h == 0.0) return a;  // the first stage of a step
  if (std::abs(h) <= kIncrementLimit_rad) return add_angle(a, sin_cos_increment(h));
  return add_angle(a, sin_cos(h));
}
/// rotate() on each lane.
template <std::size_t N>
[[gnu::always_inline]]
inline BasicSinCos<Lanes<N>> rotate(const BasicSinCos<Lanes<N>>& a, Lanes<N> h) {
  BasicSinCos<Lanes<N>> d = sin_cos_increment(h);
  const Mask<N> large = abs_of(h) > kIncrementLimit_rad;
  if (any(large)) {
    // an increment beyond the short series on some lane: sin_cos() there
    for (std::size_t lane = 0; lane < N; ++lane) {
      if (!large.bits[lane]) continue;
      const SinCos dl = sin_cos(h[lane]);
      d.sin.raw[lane] = dl.sin;
      d.cos.raw[lane] = dl.cos;
    }
  }
  const BasicSinCos<Lanes<N>> turned = add_angle(a, d);
  const Mask<N> still = h == 0.0;
  return {select(still, a.sin, turned.sin), select(still, a.cos, turned.cos)};
}

/// (c0 + c1 x) + (c2 + c3 x) x^2, with x^2 supplied: the four-term block of the polynomials
/// below, which combine such blocks with x^4 and x^8 (Estrin's scheme, so that the chain of
/// dependent operations is short).
template <class T>
[[gnu::always_inline]] inline T estrin_block(double c0, double c1, double c2, double c3, T x,
                                             T x2) {
  return (c0 + c1 * x) + (c2 + c3 * x) * x2;
}

/// Largest |x| for which fast_asin() uses its polynomial (30 deg of drift; libm beyond).
inline constexpr double kAsinPolynomialLimit = 0.5;
/// Largest difference between fast_asin() and std::asin on [-1, 1] [rad] (checked in the tests;
/// about two units in the last place at 0.5, none beyond kAsinPolynomialLimit).
inline constexpr double kAsinMaxError_rad = 5e-16;

/// asin(x) for x in [-1, 1] with t = x^2 supplied (to within rounding, in [0, 1]): for
/// t <= kAsinPolynomialLimit^2, x p(t) with p of degree 12, the Chebyshev interpolant of
/// asin(sqrt(t)) / sqrt(t) on t in [0, 0.25] (coefficients derived for this project from that
/// definition), evaluated by Estrin's scheme for a short dependency chain; std::asin beyond.
/// The caller may get t apart from x: the drift angle's sine is -v / U, and its square
/// v^2 / (u^2 + v^2) comes from a division side by side with the square root of U, so that the
/// polynomial does not wait for both in a row. Odd in x exactly when t is even (mirror symmetry
/// of the model holds bit for bit).
template <class T>
[[gnu::always_inline]] inline T asin_polynomial(T x, T t) {
  constexpr double c0 = 1.0;
  constexpr double c1 = 0.1666666666666608;
  constexpr double c2 = 0.07500000000133217;
  constexpr double c3 = 0.044642856971481015;
  constexpr double c4 = 0.03038195469112753;
  constexpr double c5 = 0.022371828834373168;
  constexpr double c6 = 0.01735912697571859;
  constexpr double c7 = 0.013886818137001081;
  constexpr double c8 = 0.012181181682239023;
  constexpr double c9 = 0.006397673799948938;
  constexpr double c10 = 0.02005797680886287;
  constexpr double c11 = -0.01727367701250652;
  constexpr double c12 = 0.03275172511579212;
  const T t2 = t * t;
  const T t4 = t2 * t2;
  const T t8 = t4 * t4;
  const T p0_7 =
      estrin_block(c0, c1, c2, c3, t, t2) + estrin_block(c4, c5, c6, c7, t, t2) * t4;
  const T p8_12 = estrin_block(c8, c9, c10, c11, t, t2) + c12 * t4;
  return x * (p0_7 + p8_12 * t8);
}

[[gnu::always_inline]]
inline double fast_asin_with_square(double x, double t) {
  if (!(t <= kAsinPolynomialLimit * kAsinPolynomialLimit)) return std::asin(x);
  return asin_polynomial(x, t);
}
/// fast_asin_with_square() on each lane.
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> fast_asin_with_square(Lanes<N> x, Lanes<N> t) {
  Lanes<N> p = asin_polynomial(x, t);
  const Mask<N> beyond = !(t <= kAsinPolynomialLimit * kAsinPolynomialLimit);
  if (!any(beyond)) return p;
  for (std::size_t lane = 0; lane < N; ++lane) {
    if (beyond.bits[lane]) p.raw[lane] = std::asin(x[lane]);
  }
  return p;
}

/// asin(x) for x in [-1, 1]: fast_asin_with_square(x, x^2). Odd in x exactly.
[[gnu::always_inline]]
inline double fast_asin(double x) { return fast_asin_with_square(x, x * x); }

/// Largest |x| for which fast_exp() reduces and scales by itself (std::exp beyond).
inline constexpr double kExpReductionLimit = 700.0;
/// Largest relative difference between fast_exp() and std::exp for |x| <= kExpReductionLimit
/// (checked in the tests; about two units in the last place).
inline constexpr double kExpMaxRelativeError = 5e-16;

/// exp(x): x = k ln 2 + r with k the nearest integer to x / ln 2 (|r| <= ln 2 / 2, ln 2 in two
/// parts so that k ln2_hi is exact), exp(r) by the degree-11 Chebyshev interpolant of exp on
/// [-ln 2 / 2, ln 2 / 2] (coefficients derived for this project from that definition) in
/// Estrin's scheme, times 2^k built in the exponent bits. std::exp for |x| > kExpReductionLimit
/// and NaN. Plain arithmetic: the same bits on every machine (default rounding mode).
[[gnu::always_inline]]
inline double fast_exp(double x) {
  if (!(std::abs(x) <= kExpReductionLimit)) return std::exp(x);
  constexpr double kInvLn2 = 1.4426950408889634;
  constexpr double kLn2Hi = 0.693147180369123816490;   // 32 significant bits of ln 2
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  constexpr double kShift = 6755399441055744.0;          // 1.5 * 2^52: rounds to an integer
  const double k = (x * kInvLn2 + kShift) - kShift;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  constexpr double c0 = 1.0;
  constexpr double c1 = 0.9999999999999996;
  constexpr double c2 = 0.5000000000000051;
  constexpr double c3 = 0.16666666666671187;
  constexpr double c4 = 0.041666666666320025;
  constexpr double c5 = 0.008333333330555269;
  constexpr double c6 = 0.001388888899458347;
  constexpr double c7 = 0.0001984127663871147;
  constexpr double c8 = 2.4801436687243466e-05;
  constexpr double c9 = 2.7550558713973794e-06;
  constexpr double c10 = 2.7652456113815543e-07;
  constexpr double c11 = 2.739707556396233e-08;
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  const double exp_r =
      (estrin_block(c0, c1, c2, c3, r, r2) + estrin_block(c4, c5, c6, c7, r, r2) * r4) +
      estrin_block(c8, c9, c10, c11, r, r2) * r8;
  // 2^k for |k| <= 1010: the biased exponent in bits 52..62
  const auto biased = static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + 1023);
  return exp_r * std::bit_cast<double>(biased << 52);
}

/// Largest z for which fast_exp_minus() uses its polynomial (fast_exp() beyond).
inline constexpr double kExpMinusPolynomialLimit = 2.0;
/// Largest relative difference between fast_exp_minus(z) and std::exp(-z) for z >= 0 (checked
/// in the tests; about three units in the last place near z = 2).
inline constexpr double kExpMinusMaxRelativeError = 8e-16;

/// exp(-z) for z >= 0 (the propeller wake's exponentials, whose arguments are mostly small):
/// for z <= kExpMinusPolynomialLimit the degree-15 Chebyshev approximation of exp(-1 - y) on
/// y = z - 1 in [-1, 1] (coefficients derived for this project from that definition) in
/// Estrin's scheme, with no range reduction, so that it waits for fewer operations in a row
/// than fast_exp(); fast_exp(-z) beyond and for NaN.
template <class T>
[[gnu::always_inline]] inline T exp_minus_polynomial(T z) {
  constexpr double c0 = 0.36787944117144233;
  constexpr double c1 = -0.36787944117144233;
  constexpr double c2 = 0.18393972058572122;
  constexpr double c3 = -0.06131324019524039;
  constexpr double c4 = 0.015328310048808635;
  constexpr double c5 = -0.0030656620097619337;
  constexpr double c6 = 0.0005109436683053555;
  constexpr double c7 = -7.299195261406789e-05;
  constexpr double c8 = 9.123994030784062e-06;
  constexpr double c9 = -1.0137771169344401e-06;
  constexpr double c10 = 1.0137780979040254e-07;
  constexpr double c11 = -9.216161380571426e-09;
  constexpr double c12 = 7.678974974218884e-10;
  constexpr double c13 = -5.90711356198195e-11;
  constexpr double c14 = 4.290730862162969e-12;
  constexpr double c15 = -2.8548939764408095e-13;
  const T y = z - 1.0;
  const T y2 = y * y;
  const T y4 = y2 * y2;
  const T y8 = y4 * y4;
  const T p0_7 =
      estrin_block(c0, c1, c2, c3, y, y2) + estrin_block(c4, c5, c6, c7, y, y2) * y4;
  const T p8_15 =
      estrin_block(c8, c9, c10, c11, y, y2) + estrin_block(c12, c13, c14, c15, y, y2) * y4;
  return p0_7 + p8_15 * y8;
}

[[gnu::always_inline]]
inline double fast_exp_minus(double z) {
  if (!(z <= kExpMinusPolynomialLimit)) return fast_exp(-z);
  return exp_minus_polynomial(z);
}
/// fast_exp_minus() on each lane.
template <std::size_t N>
[[gnu::always_inline]] inline Lanes<N> fast_exp_minus(Lanes<N> z) {
  Lanes<N> p = exp_minus_polynomial(z);
  const Mask<N> beyond = !(z <= kExpMinusPolynomialLimit);
  if (!any(beyond)) return p;
  for (std::size_t lane = 0; lane < N; ++lane) {
    if (beyond.bits[lane]) p.raw[lane] = fast_exp(-z[lane]);
  }
  return p;
}

}  // namespace lastmile::sim::detail
