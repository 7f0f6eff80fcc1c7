// The "ompl" planner on pr2_lite at the paper's table: a right-arm reach over the table
// around a wall, and a base drive around the table, each planned with one collision plugin
// and re-checked densely with the other; an obstructed start names what obstructs it.
#include <gtest/gtest.h>

#include <cmath>

#include "motion_fixtures.h"

namespace refinery::test {
namespace {

constexpr double kTurn = 2.0 * 3.14159265358979323846;

// Largest difference, with the continuous joints (`angular` indices) compared modulo turns.
double gapModTurns(const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::vector<int> angular) {
  double gap = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double d = a[i] - b[i];
    if (std::find(angular.begin(), angular.end(), static_cast<int>(i)) != angular.end())
      d = std::remainder(d, kTurn);
    gap = std::max(gap, std::abs(d));
  }
  return gap;
}

struct PluginPair {
  std::string plan_with;
  std::string check_with;
};
void PrintTo(const PluginPair& pair, std::ostream* out) {
  *out << pair.plan_with << " checked by " << pair.check_with;
}

class Pr2LiteMotion : public ::testing::TestWithParam<PluginPair> {
 protected:
  Pr2TableReach problem_ = Pr2TableReach::make();
};

TEST_P(Pr2LiteMotion, RightArmReachesOverTheTableAroundTheWall) {
  // No padding here (pr2_lite's links sit closer than a centimetre to their neighbours, e.g.
  // the shoulders to the torso); instead the planner checks every 5 mrad and the other
  // plugin re-checks every 2.5 mrad. Seeded and converged, the path is the same every run.
  auto plan_world = problem_.world(GetParam().plan_with);
  auto check_world = problem_.world(GetParam().check_with);
  const JointGroup& arm = problem_.robot->group("right_arm");
  const Eigen::VectorXd start = problem_.start.groupPositions(arm);
  ASSERT_EQ(firstCollision(*check_world, problem_.start, "right_arm", {start}, 1.0), "");
  ASSERT_EQ(firstCollision(*check_world, problem_.start, "right_arm", {problem_.goal}, 1.0), "");
  // The straight joint-space line runs into the wall (or the cans): planning is needed.
  ASSERT_NE(firstCollision(*check_world, problem_.start, "right_arm", {start, problem_.goal}, 0.01),
            "");

  auto planner = makeOmpl("{resolution: 0.005, time_limit: 10, simplify_time: 5}");
  const MotionPlanResult result =
      planner->plan({"right_arm", problem_.start, problem_.goal}, *plan_world, Deadline::never());
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_NE(result.message.find("R^5 x SO2^2"), std::string::npos) << result.message;
  EXPECT_EQ(result.path.front(), start);
  EXPECT_LT(gapModTurns(result.path.back(), problem_.goal, {4, 6}), 1e-9);
  EXPECT_EQ(firstCollision(*check_world, problem_.start, "right_arm", result.path, 0.0025), "");
}

TEST_P(Pr2LiteMotion, BaseDrivesAroundTheTableInSE2) {
  RobotState start = problem_.start;
  for (const auto& [name, value] : problem_.robot->groupState("arms", "tucked"))
    start.setPosition(name, value);
  auto plan_world = problem_.world(GetParam().plan_with);
  auto check_world = problem_.world(GetParam().check_with);
  // To the far side of the table, facing it: straight through would hit the table.
  const Eigen::Vector3d goal(2.1, 0.0, 3.14159265358979323846);
  ASSERT_NE(firstCollision(*check_world, start, "base", {Eigen::Vector3d::Zero(), goal}, 0.01), "");

  auto planner = makeOmpl(
      "{resolution: 0.005, time_limit: 10, simplify_time: 5, base_bounds: [-1.5, 3.5, -2.5, 2.5]}");
  const MotionPlanResult result =
      planner->plan({"base", start, goal}, *plan_world, Deadline::never());
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  EXPECT_NE(result.message.find("RRTConnect in SE2(x=x, y=y, theta=theta)"), std::string::npos)
      << result.message;
  EXPECT_EQ(result.path.front(), Eigen::VectorXd(Eigen::Vector3d::Zero()));
  EXPECT_LT(gapModTurns(result.path.back(), goal, {2}), 1e-9);
  EXPECT_EQ(firstCollision(*check_world, start, "base", result.path, 0.0025), "");
  for (const auto& q : result.path) {
    EXPECT_GE(q[0], -1.5);
    EXPECT_LE(q[0], 3.5);
    EXPECT_GE(std::abs(q[1]), 0.0);
    EXPECT_LE(std::abs(q[1]), 2.5);
  }
}

TEST_P(Pr2LiteMotion, ArmStretchedThroughTheWallIsAnInvalidStartNamingTheWall) {
  auto world = problem_.world(GetParam().plan_with);
  RobotState start = problem_.start;
  start.setGroupPositions(problem_.robot->group("right_arm"), Eigen::VectorXd::Zero(7));
  const auto result =
      makeOmpl()->plan({"right_arm", start, problem_.goal}, *world, Deadline::never());
  EXPECT_EQ(result.status, MotionStatus::InvalidStart);
  EXPECT_TRUE(result.collisions.involves("wall"));
  EXPECT_NE(result.message.find("wall"), std::string::npos) << result.message;
}

INSTANTIATE_TEST_SUITE_P(OtherPlugin, Pr2LiteMotion,
                         ::testing::Values(PluginPair{"bullet", "fcl"},
                                           PluginPair{"fcl", "bullet"}),
                         [](const ::testing::TestParamInfo<PluginPair>& info) {
                           return info.param.plan_with + "_checked_by_" + info.param.check_with;
                         });

}  // namespace
}  // namespace refinery::test
