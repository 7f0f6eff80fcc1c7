#pragma once
// Angles into the bounds of OMPL's SO2StateSpace, [-pi, pi): its distance() asserts that
// both states lie within them (Debian's OMPL keeps its assertions), so a heading of
// exactly +pi, which std::remainder and rounding can both give, aborts the process.

#include <cmath>

namespace refinery::detail {

inline double wrapAngle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  const double w = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return w >= kPi ? w - 2.0 * kPi : w;
}

}  // namespace refinery::detail
