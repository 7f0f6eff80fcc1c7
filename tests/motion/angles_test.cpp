// plugins/ompl_motion/angles.h: every angle comes out within OMPL's own SO2 bounds,
// [-pi, pi), as SO2StateSpace::satisfiesBounds checks them. A heading of exactly +pi from
// the base shortcuts (std::remainder's [-pi, pi]) aborted a TAMP bench in SO2's distance().
// so2Step turns the way OMPL's SO2 interpolation does, half turns included: a base path
// handed back turning -pi where the planner had checked +pi grazed a table in FCL's re-check.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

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

TEST(So2Step, TurnsTheWayOmplsInterpolationTurns) {
  ompl::base::SO2StateSpace so2;
  ompl::base::State* from = so2.allocState();
  ompl::base::State* to = so2.allocState();
  ompl::base::State* mid = so2.allocState();
  auto value = [](ompl::base::State* s) -> double& {
    return s->as<ompl::base::SO2StateSpace::StateType>()->value;
  };
  // Half turns exactly (both ways, the one a pr2_lite base path took), near them, and others.
  const double yaw = -0.75 * kPi;  // -2.356..., as in the clutter ladder's base motion
  const std::vector<std::pair<double, double>> pairs = {{yaw, wrapAngle(yaw + kPi)},
                                                        {wrapAngle(yaw + kPi), yaw},
                                                        {-kPi, 0.0},
                                                        {0.0, -kPi},
                                                        {-0.5 * kPi, 0.5 * kPi},
                                                        {0.5 * kPi, -0.5 * kPi},
                                                        {3.0, -3.0},
                                                        {-3.0, 3.0},
                                                        {0.1, 0.2},
                                                        {-kPi, std::nextafter(kPi, 0.0)}};
  for (const auto& [a, b] : pairs) {
    value(from) = a;
    value(to) = b;
    so2.interpolate(from, to, 0.5, mid);
    // Half the turn is at most a quarter turn, so the midpoint names the direction.
    EXPECT_NEAR(so2Step(a, b) / 2.0, wrapAngle(value(mid) - a), 1e-12) << a << " -> " << b;
  }
  EXPECT_EQ(so2Step(-kPi / 2, kPi / 2), kPi);
  EXPECT_EQ(so2Step(kPi / 2, -kPi / 2), -kPi);
  for (ompl::base::State* s : {from, to, mid}) so2.freeState(s);
}

}  // namespace
}  // namespace refinery::detail
