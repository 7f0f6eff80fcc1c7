// plugins/ompl_motion/angles.h: every angle comes out within OMPL's own SO2 bounds,
// [-pi, pi), as SO2StateSpace::satisfiesBounds checks them. A heading of exactly +pi from
// the base shortcuts (std::remainder's [-pi, pi]) aborted a TAMP bench in SO2's distance().
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ompl/base/spaces/SO2StateSpace.h>

#include "angles.h"

namespace refinery::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(WrapAngle, EveryAngleLandsWithinSO2sBounds) {
  ompl::base::SO2StateSpace so2;
  ompl::base::State* state = so2.allocState();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double centre : {kPi, -kPi, 3 * kPi, -3 * kPi, 0.0, 2 * kPi, 101 * kPi}) {
    double a = centre;
    for (int k = 0; k < 4; ++k) a = std::nextafter(a, -inf);
    for (int k = 0; k < 9; ++k, a = std::nextafter(a, inf)) {
      state->as<ompl::base::SO2StateSpace::StateType>()->value = wrapAngle(a);
      EXPECT_TRUE(so2.satisfiesBounds(state)) << "angle " << a << " -> " << wrapAngle(a);
    }
  }
  so2.freeState(state);
  EXPECT_EQ(wrapAngle(kPi), -kPi);
  EXPECT_NEAR(wrapAngle(2.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.75 * kPi), -0.75 * kPi, 1e-15);
}

}  // namespace
}  // namespace refinery::detail
