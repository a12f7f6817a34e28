// The model's inline approximations of asin and exp against libm: their largest error, which
// must stay far below any model error (the MMG coefficients hold to a few per cent).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "fast_math.hpp"

namespace lastmile::sim::detail {

namespace {
constexpr int kGridPoints = 2000001;
constexpr std::uint64_t kSeed = 20261213;
}  // namespace

TEST_CASE("fast_asin stays within its stated error of std::asin on the whole domain") {
  double worst_rad = 0.0;
  for (int i = 0; i < kGridPoints; ++i) {
    const double x = -1.0 + 2.0 * static_cast<double>(i) / (kGridPoints - 1);
    worst_rad = std::max(worst_rad, std::abs(fast_asin(x) - std::asin(x)));
  }
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> small(-kAsinPolynomialLimit, kAsinPolynomialLimit);
  for (int i = 0; i < kGridPoints; ++i) {
    const double x = small(rng);
    worst_rad = std::max(worst_rad, std::abs(fast_asin(x) - std::asin(x)));
  }
  MESSAGE("largest |fast_asin - asin| " << worst_rad << " rad (seed " << kSeed << ")");
  CHECK(worst_rad <= kAsinMaxError_rad);
}

TEST_CASE("sin_cos_increment stays within its stated error of std::sin and std::cos") {
  double worst = 0.0;
  for (int i = 0; i < kGridPoints; ++i) {
    const double h =
        kIncrementLimit_rad * (-1.0 + 2.0 * static_cast<double>(i) / (kGridPoints - 1));
    const SinCos d = sin_cos_increment(h);
    worst = std::max({worst, std::abs(d.sin - std::sin(h)), std::abs(d.cos - std::cos(h))});
  }
  MESSAGE("largest difference " << worst << " for |h| <= " << kIncrementLimit_rad << " rad");
  CHECK(worst <= kIncrementMaxError);
}

TEST_CASE("fast_asin is odd and exact at zero, so mirrored motions stay mirrored") {
  CHECK(fast_asin(0.0) == 0.0);
  for (int i = 1; i <= 1000; ++i) {
    const double x = 0.001 * i;
    CHECK(fast_asin(-x) == -fast_asin(x));
  }
  CHECK(std::isnan(fast_asin(std::nan(""))));
}

TEST_CASE("fast_exp stays within its stated relative error of std::exp") {
  double worst = 0.0;
  const auto check_at = [&](double x) {
    const double exact = std::exp(x);
    worst = std::max(worst, std::abs(fast_exp(x) - exact) / exact);
  };
  for (int i = 0; i < kGridPoints; ++i) {
    check_at(-kExpReductionLimit + 2.0 * kExpReductionLimit * i / (kGridPoints - 1));
  }
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> wake(-8.0, 0.0);  // the wake arguments
  for (int i = 0; i < kGridPoints; ++i) check_at(wake(rng));
  MESSAGE("largest relative |fast_exp - exp| " << worst << " (seed " << kSeed << ")");
  CHECK(worst <= kExpMaxRelativeError);
  CHECK(fast_exp(0.0) == 1.0);
  CHECK(fast_exp(-1000.0) == 0.0);
  CHECK(std::isnan(fast_exp(std::nan(""))));
}

TEST_CASE("fast_exp_minus stays within its stated relative error of std::exp(-z)") {
  double worst = 0.0;
  const auto check_at = [&](double z) {
    const double exact = std::exp(-z);
    worst = std::max(worst, std::abs(fast_exp_minus(z) - exact) / exact);
  };
  // the polynomial's interval densely, then the wake arguments on both sides of its limit
  for (int i = 0; i < kGridPoints; ++i) {
    check_at(kExpMinusPolynomialLimit * i / (kGridPoints - 1));
  }
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> wake(0.0, 8.0);
  for (int i = 0; i < kGridPoints; ++i) check_at(wake(rng));
  MESSAGE("largest relative |fast_exp_minus - exp(-z)| " << worst << " (seed " << kSeed << ")");
  CHECK(worst <= kExpMinusMaxRelativeError);
  CHECK(fast_exp_minus(1000.0) == 0.0);
  CHECK(std::isnan(fast_exp_minus(std::nan(""))));
}

}  // namespace lastmile::sim::detail
