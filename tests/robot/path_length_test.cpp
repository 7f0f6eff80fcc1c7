// pathLength: metres of (x, y) travel for pr2_lite's base (its x, y, theta joints), the
// joint-space length for an arm (continuous joints the short way round), and the ratio
// to the straight line that run --json and runs.jsonl report.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "refinery/error.h"
#include "refinery/path_length.h"
#include "test_support.h"

namespace refinery {
namespace {

std::shared_ptr<const RobotModel> pr2Lite() {
  return RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf");
}

Trajectory through(const std::string& group, std::vector<Eigen::VectorXd> waypoints) {
  Trajectory t;
  t.group = group;
  t.waypoints = std::move(waypoints);
  return t;
}

TEST(PathLength, BaseDetourIsMetresOfTravelAgainstTheStraightLine) {
  auto robot = pr2Lite();
  // 1 m ahead by way of a point 1 m to the side: 2 * sqrt(1.25) m for a 1 m straight line,
  // turning a quarter turn and back.
  const PathLength p =
      pathLength(through("base", {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 1.0, M_PI / 2),
                                  Eigen::Vector3d(1.0, 0, 0)}),
                 *robot);
  EXPECT_TRUE(p.planar_base);
  EXPECT_NEAR(p.length, 2.0 * std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(p.straight, 1.0, 1e-12);
  EXPECT_NEAR(p.ratio(), 2.0 * std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(p.rotation, M_PI, 1e-12);
  // Turning across +-pi is the short way: 0.2 rad, not 2 pi - 0.2.
  const PathLength turn = pathLength(
      through("base", {Eigen::Vector3d(0, 0, M_PI - 0.1), Eigen::Vector3d(0, 0, -M_PI + 0.1)}),
      *robot);
  EXPECT_NEAR(turn.rotation, 0.2, 1e-12);
  EXPECT_EQ(turn.length, 0.0);
  EXPECT_EQ(turn.ratio(), 1.0) << "turning on the spot is no detour";
}

TEST(PathLength, ArmIsJointSpaceLengthWithContinuousJointsTheShortWay) {
  auto robot = pr2Lite();
  const JointGroup& arm = robot->group("left_arm");
  const Eigen::Index n = static_cast<Eigen::Index>(arm.variables.size());
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd b = a;
  Eigen::VectorXd c = a;
  b[0] = 0.3;  // shoulder pan
  c[0] = 0.3;
  c[1] = 0.4;  // shoulder lift
  PathLength p = pathLength(through("left_arm", {a, b, c}), *robot);
  EXPECT_FALSE(p.planar_base);
  EXPECT_NEAR(p.length, 0.7, 1e-12);
  EXPECT_NEAR(p.straight, 0.5, 1e-12);
  EXPECT_NEAR(p.ratio(), 1.4, 1e-12);
  // The forearm roll is continuous: from pi - 0.1 to -pi + 0.1 is 0.2 rad.
  int roll = -1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (robot->variableNames()[arm.variables[static_cast<std::size_t>(i)]] ==
        "l_forearm_roll_joint")
      roll = static_cast<int>(i);
  ASSERT_GE(roll, 0);
  Eigen::VectorXd d = a;
  Eigen::VectorXd e = a;
  d[roll] = M_PI - 0.1;
  e[roll] = -M_PI + 0.1;
  p = pathLength(through("left_arm", {d, e}), *robot);
  EXPECT_NEAR(p.length, 0.2, 1e-12);
  // A path that comes back where it started has no finite ratio.
  p = pathLength(through("left_arm", {a, b, a}), *robot);
  EXPECT_EQ(p.ratio(), std::numeric_limits<double>::infinity());
  EXPECT_THROW(pathLength(through("no_such_group", {a}), *robot), ModelError);
}

}  // namespace
}  // namespace refinery
