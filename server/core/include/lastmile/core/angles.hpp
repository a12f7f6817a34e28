#pragma once
/// \file angles.hpp
/// Angle wrapping. Headings are kept in [0, 2*pi); differences are taken with wrap_pi().

#include <cmath>

#include "lastmile/core/units.hpp"

namespace lastmile::core {

/// Wraps an angle [rad] into [0, 2*pi).
inline double wrap_two_pi(double angle_rad) {
  // already in range (a heading after a step, mostly): fmod would return it unchanged
  if (angle_rad >= 0.0 && angle_rad < kTwoPi) return angle_rad;
  double wrapped = std::fmod(angle_rad, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  // fmod of a tiny negative number plus 2*pi can round to exactly 2*pi
  if (wrapped >= kTwoPi) wrapped = 0.0;
  return wrapped;
}

/// Wraps an angle [rad] into [-pi, pi).
inline double wrap_pi(double angle_rad) { return wrap_two_pi(angle_rad + kPi) - kPi; }

/// Signed smallest difference a - b [rad], in [-pi, pi).
inline double angle_diff(double a_rad, double b_rad) { return wrap_pi(a_rad - b_rad); }

}  // namespace lastmile::core
