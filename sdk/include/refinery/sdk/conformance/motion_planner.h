#pragma once
/// @file
/// The conformance suite every MotionPlanner must pass (Refinery's "ompl" does, with either
/// collision plugin): basic contracts on the planar test arm of collision_test_helpers.h.
/// GoogleTest, value-parameterised over a planner factory and a collision-world factory.
///
/// Use it from ONE test source of your project (it defines the tests):
///
///     #include <refinery/sdk/conformance/motion_planner.h>
///     using refinery::testing::MotionPlannerConformance;   // the fixture
///     INSTANTIATE_TEST_SUITE_P(MyPlanner, MotionPlannerConformance,
///         ::testing::Values(refinery::testing::MotionPlannerFactoryParam{
///             "my_planner", [] { return std::shared_ptr<refinery::MotionPlanner>(makeMine()); },
///             [](std::shared_ptr<const refinery::RobotModel> robot) { return makeWorld(robot);
///             }}),
///         refinery::testing::MotionPlannerFactoryParam::name);
///
/// The arm (group "arm": shoulder, elbow, both revolute in [-3.1, 3.1], turning about z)
/// stands between two posts at (0, +-0.5): the upper arm hits one whenever the shoulder
/// points at it, so the shoulder cannot get from 0 to 3.0 at all.
///
/// What is checked: a trivial problem is solved with a path from the start to the goal
/// whose waypoints are inside the limits and whose motion is collision-free; a start or goal
/// in collision is InvalidStart / InvalidGoal naming what collided; the impossible problem
/// ends as NoSolution or Timeout by a short deadline, and as Timeout when the deadline has
/// already passed; nothing throws.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/deadline.h"
#include "refinery/error.h"
#include "refinery/motion_planner.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/sdk/conformance/collision_test_helpers.h"

namespace refinery::testing {

using MotionPlannerFactoryFn = std::function<std::shared_ptr<MotionPlanner>()>;
/// Makes a collision world for the robot (as in collision_world.h's suite).
using MotionWorldFactoryFn =
    std::function<std::shared_ptr<CollisionWorld>(std::shared_ptr<const RobotModel> robot)>;

struct MotionPlannerFactoryParam {
  std::string label;  ///< a C identifier: it names the instantiated tests
  MotionPlannerFactoryFn make_planner;
  MotionWorldFactoryFn make_world;
  /// The deadline of the solvable problems, seconds (generous: it only bounds a hang).
  double solve_seconds = 10.0;
  /// The deadline of the impossible problem, seconds.
  double impossible_seconds = 0.5;

  static std::string name(const ::testing::TestParamInfo<MotionPlannerFactoryParam>& info) {
    return info.param.label;
  }
};

inline void PrintTo(const MotionPlannerFactoryParam& param, std::ostream* os) {
  *os << param.label;
}

/// The fixture: the arm, a world with the two posts, and the planner.
class MotionPlannerConformance : public ::testing::TestWithParam<MotionPlannerFactoryParam> {
 protected:
  void SetUp() override {
    robot_ = loadConformanceArm(true);
    world_ = GetParam().make_world(robot_);
    ASSERT_TRUE(world_) << "the world factory returned null";
    world_->addObject("post_left", single(Shape::box(0.1, 0.1, 0.1)), at(0, 0.5, 0.25));
    world_->addObject("post_right", single(Shape::box(0.1, 0.1, 0.1)), at(0, -0.5, 0.25));
    planner_ = GetParam().make_planner();
    ASSERT_TRUE(planner_) << "the planner factory returned null";
  }

  /// The arm at (shoulder, elbow).
  RobotState state(double shoulder, double elbow) const {
    RobotState s(robot_);
    s.setGroupPositions(robot_->group("arm"), Eigen::Vector2d(shoulder, elbow));
    return s;
  }
  MotionPlanResult plan(const RobotState& start, const Eigen::Vector2d& goal,
                        Deadline deadline) const {
    return planner_->plan(MotionRequest{"arm", start, goal}, *world_, deadline);
  }
  /// The first waypoint (or point every 0.01 rad between waypoints) in collision or out of
  /// the limits, described; "" when the whole path is fine.
  std::string pathProblem(const RobotState& start, const std::vector<Eigen::VectorXd>& path) {
    const JointGroup& group = robot_->group("arm");
    RobotState s = start;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Eigen::VectorXd from = path[k];
      const Eigen::VectorXd to = k + 1 < path.size() ? path[k + 1] : path[k];
      const double length = (to - from).cwiseAbs().maxCoeff();
      const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
      for (int i = 0; i <= steps; ++i) {
        const Eigen::VectorXd q = from + (to - from) * (static_cast<double>(i) / steps);
        if (q.size() != 2 || q.cwiseAbs().maxCoeff() > 3.1 + 1e-9)
          return "waypoint " + std::to_string(k) + " is outside the limits";
        s.setGroupPositions(group, q);
        world_->setRobotState(s);
        CollisionReport report;
        if (world_->inCollision(&report)) {
          std::string text = "after waypoint " + std::to_string(k) + " it collides:";
          for (const auto& c : report.contacts) text += " " + c.body_a + "/" + c.body_b;
          return text;
        }
      }
    }
    return "";
  }

  std::shared_ptr<const RobotModel> robot_;
  std::shared_ptr<CollisionWorld> world_;
  std::shared_ptr<MotionPlanner> planner_;
};

}  // namespace refinery::testing

namespace refinery::testing {

TEST_P(MotionPlannerConformance, SolvesATrivialProblem) {
  const RobotState start = state(0.0, 0.0);
  const Eigen::Vector2d goal(-1.0, 0.5);
  const MotionPlanResult result = plan(start, goal, Deadline::in(GetParam().solve_seconds));
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_LT((result.path.front() - Eigen::Vector2d(0.0, 0.0)).norm(), 1e-9);
  EXPECT_LT((result.path.back() - goal).norm(), 1e-6);
  EXPECT_EQ(pathProblem(start, result.path), "");
}

TEST_P(MotionPlannerConformance, PlansAgainAfterASolvedCall) {
  const RobotState start = state(0.0, 0.0);
  for (const Eigen::Vector2d& goal : {Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d(1.0, -0.5)}) {
    const MotionPlanResult result = plan(start, goal, Deadline::in(GetParam().solve_seconds));
    ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
    EXPECT_LT((result.path.back() - goal).norm(), 1e-6);
  }
}

TEST_P(MotionPlannerConformance, ReportsAGoalInCollision) {
  const MotionPlanResult result =
      plan(state(0.0, 0.0), Eigen::Vector2d(M_PI / 2, 0.0), Deadline::in(GetParam().solve_seconds));
  EXPECT_EQ(result.status, MotionStatus::InvalidGoal) << result.message;
  EXPECT_TRUE(result.collisions.involves("post_left")) << result.message;
}

TEST_P(MotionPlannerConformance, ReportsAStartInCollision) {
  const MotionPlanResult result = plan(state(-M_PI / 2, 0.0), Eigen::Vector2d(0.0, 0.0),
                                       Deadline::in(GetParam().solve_seconds));
  EXPECT_EQ(result.status, MotionStatus::InvalidStart) << result.message;
  EXPECT_TRUE(result.collisions.involves("post_right")) << result.message;
}

TEST_P(MotionPlannerConformance, ImpossibleProblemFailsByTheDeadline) {
  // Start and goal are both free, but the shoulder cannot pass either post.
  const MotionPlanResult result =
      plan(state(0.0, 0.0), Eigen::Vector2d(3.0, 0.0), Deadline::in(GetParam().impossible_seconds));
  EXPECT_TRUE(result.status == MotionStatus::NoSolution || result.status == MotionStatus::Timeout)
      << toString(result.status) << ": " << result.message;
}

TEST_P(MotionPlannerConformance, PassedDeadlineIsATimeout) {
  const Deadline passed = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  const MotionPlanResult result = plan(state(0.0, 0.0), Eigen::Vector2d(3.0, 0.0), passed);
  EXPECT_EQ(result.status, MotionStatus::Timeout)
      << toString(result.status) << ": " << result.message;
}

}  // namespace refinery::testing
