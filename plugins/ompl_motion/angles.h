#pragma once
// Angles into the bounds of OMPL's SO2StateSpace, [-pi, pi): its distance() asserts that
// both states lie within them (Debian's OMPL keeps its assertions), so a heading of
// exactly +pi, which std::remainder and rounding can both give, aborts the process.
// so2Step is the turn SO2StateSpace::interpolate makes between two such angles, which is
// what the planner checked; wrapAngle of their difference differs from it at a half turn.

#include <cmath>

namespace refinery::detail {

inline double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  const double w = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return w >= kPi ? w - 2.0 * kPi : w;
}

/// The signed turn from `from` to `to` (both in [-pi, pi)) that OMPL's SO2 interpolation
/// makes: the plain difference up to a half turn, inclusive (so +pi stays +pi, where
/// wrapAngle would give -pi: a path handed back turning the other way than it was checked).
inline double so2Step(double from, double to) {
  constexpr double kPi = 3.14159265358979323846;
  const double d = to - from;
  if (std::fabs(d) <= kPi) return d;
  return d > 0.0 ? d - 2.0 * kPi : d + 2.0 * kPi;
}

}  // namespace refinery::detail
