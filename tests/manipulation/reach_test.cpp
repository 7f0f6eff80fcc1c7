// Reach (reach.h): which arms reach each target from the start, which targets get a base
// pose of their own (whether the base moves is the task planner's choice), and a goal
// target that cannot be reached from anywhere is reported at once, naming it.
#include <gtest/gtest.h>

#include "manipulation/manipulation_domain.h"
#include "manipulation/reach.h"
#include "manipulation/scenarios.h"
#include "manipulation/symbols.h"
#include "pick_place_fixture.h"
#include "refinery/error.h"

namespace refinery {
namespace {

ManipulationProblem problemWith(double can_x, double can_y, double goal_x, double goal_y,
                                const std::function<void(SceneBuilder&)>& extra = nullptr,
                                const Eigen::Vector3d& base = Eigen::Vector3d::Zero()) {
  return test::paperTableProblem(can_x, can_y, goal_x, goal_y, extra, base);
}

class Reach : public ::testing::Test {
 protected:
  void decide(ManipulationProblem& problem) {
    test::OperatorRig rig(problem);
    ReachCheck check;
    check.arms = &rig.arms();
    const std::map<std::string, IkSolver> ik = test::feasibilityIk(rig.robot(), rig.arms());
    check.ik = &ik;
    decideReach(problem, rig.initial(), rig.world(), check, "test.yaml: problem");
  }
};

TEST_F(Reach, WhatEveryArmReachesFromTheStartGetsABasePoseOfItsOwnToo) {
  ManipulationProblem problem = problemWith(0.78, 0.05, 0.80, -0.24);
  decide(problem);
  EXPECT_TRUE(problem.reachedFromStart("can1"));
  EXPECT_TRUE(problem.reachedFromStart("target"));
  // Both arms reach can1 from the start, at its centre; its real grasps (or a tower built
  // on it) may not be, so the task planner may still drive closer.
  EXPECT_EQ(problem.arms_reaching.at("can1"), (std::set<std::string>{"left", "right"}));
  EXPECT_TRUE(problem.hasBaseTarget("can1"));
  EXPECT_EQ(basesReaching(problem, "left", "can1"),
            (std::vector<std::string>{"bp_start", "bp_can1"}));
  EXPECT_TRUE(problem.unreachable.empty());
}

TEST_F(Reach, AGoalOutOfReachOfTheStartIsOfferedFromItsOwnBasePoseOnly) {
  // The goal region on the table's far side, 1.4 m along y: out of reach from the start.
  ManipulationProblem problem =
      problemWith(0.74, 0.62, 0.80, -0.62, nullptr, Eigen::Vector3d(0.0, 0.62, 0.0));
  decide(problem);
  EXPECT_FALSE(problem.reachedFromStart("target"));
  EXPECT_TRUE(problem.hasBaseTarget("target"));
  EXPECT_EQ(basesReaching(problem, "left", "target"), (std::vector<std::string>{"bp_target"}));
  const auto can = basesReaching(problem, "left", "can1");
  EXPECT_NE(std::find(can.begin(), can.end(), "bp_start"), can.end());
}

TEST_F(Reach, PaperScenarioFiveReachesNothingFromTheStartAndScenarioOneDoes) {
  for (std::uint64_t seed : {1, 2, 3}) {
    ManipulationProblem five = generateScenario(paperScenario(5, seed), test::pr2LiteStart());
    decide(five);
    for (const auto& [target, arms] : five.arms_reaching) EXPECT_TRUE(arms.empty()) << target;
    EXPECT_TRUE(five.hasBaseTarget("can1")) << seed;
    EXPECT_TRUE(five.hasBaseTarget("target")) << seed;
    ManipulationProblem one = generateScenario(paperScenario(1, seed), test::pr2LiteStart());
    decide(one);
    EXPECT_TRUE(one.reachedFromStart("can1")) << seed;
  }
}

TEST_F(Reach, AnArmThatDoesNotReachATargetFromTheStartIsOfferedItFromItsBasePose) {
  // Far to the robot's left: the left arm reaches it, the right arm does not.
  ManipulationProblem problem = problemWith(0.74, 0.50, 0.80, 0.30);
  decide(problem);
  ASSERT_TRUE(problem.reachedFromStart("can1"));
  EXPECT_EQ(problem.arms_reaching.at("can1").count("left"), 1u);
  EXPECT_EQ(problem.arms_reaching.at("can1").count("right"), 0u);
  EXPECT_EQ(basesReaching(problem, "right", "can1"), (std::vector<std::string>{"bp_can1"}));
  EXPECT_TRUE(armReaches(problem, "right", "can1"));  // from bp_can1
}

TEST_F(Reach, AnObjectNoBasePoseReachesIsOfferedToNoArmAndSaysWhy) {
  // A second can walled in; the goal's can is free: the problem stands, the walled-in can
  // is offered to nobody, and the reason is kept for explanations.
  ManipulationProblem problem = problemWith(0.78, 0.05, 0.80, -0.24, [](SceneBuilder& b) {
    const Shape can = Shape::cylinder(0.05, 0.25);
    // Out of the arms' reach from the start (1.27 m away), walled in on the table.
    b.addMovable("can2", can, b.poseOn("table", can, 1.15, 0.55));
    const Shape wall_x = Shape::box(0.02, 0.30, 1.2);
    const Shape wall_y = Shape::box(0.30, 0.02, 1.2);
    b.addFixed("wall_n", wall_x, b.poseOn("table", wall_x, 1.29, 0.55));
    b.addFixed("wall_s", wall_x, b.poseOn("table", wall_x, 1.01, 0.55));
    b.addFixed("wall_e", wall_y, b.poseOn("table", wall_y, 1.15, 0.41));
    b.addFixed("wall_w", wall_y, b.poseOn("table", wall_y, 1.15, 0.69));
  });
  decide(problem);
  EXPECT_FALSE(problem.hasBaseTarget("can2"));
  EXPECT_FALSE(armReaches(problem, "left", "can2"));
  EXPECT_FALSE(armReaches(problem, "right", "can2"));
  ASSERT_EQ(problem.unreachable.count("can2"), 1u);
  EXPECT_NE(problem.unreachable.at("can2").find("no arm reaches it"), std::string::npos);
}

TEST_F(Reach, AWalledInObjectIsReportedAtOnceByName) {
  // Tall walls close around the can: no arm gets to it from the start or from any base
  // pose near it.
  ManipulationProblem problem = problemWith(
      1.0, 0.0, 0.80, -0.40,
      [](SceneBuilder& b) {
        const Shape wall_x = Shape::box(0.02, 0.30, 1.2);
        const Shape wall_y = Shape::box(0.30, 0.02, 1.2);
        b.addFixed("wall_n", wall_x, b.poseOn("table", wall_x, 1.14, 0.0));
        b.addFixed("wall_s", wall_x, b.poseOn("table", wall_x, 0.86, 0.0));
        b.addFixed("wall_e", wall_y, b.poseOn("table", wall_y, 1.0, -0.14));
        b.addFixed("wall_w", wall_y, b.poseOn("table", wall_y, 1.0, 0.14));
      },
      Eigen::Vector3d(-0.6, 0.0, 0.0));
  try {
    decide(problem);
    FAIL() << "a walled-in can was accepted";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("object 'can1'"), std::string::npos) << message;
    EXPECT_NE(message.find("cannot be reached from anywhere"), std::string::npos) << message;
    EXPECT_NE(message.find("test.yaml"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace refinery
