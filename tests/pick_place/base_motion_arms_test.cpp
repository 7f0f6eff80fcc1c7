// The pick-place domain's base_motion_arms setting, on examples/pick_place/two_tables.yaml
// (a mug carried 1.6 m to another table): before each base motion the free arms tuck and
// the arm that holds the mug folds into its carry pose; after it the free arms unfold to
// where they were. The motion stays collision-free in both collision plugins. A state the
// SRDF lacks is a located ConfigError.
#include <gtest/gtest.h>

#include "pick_place_fixture.h"
#include "refinery/run_config.h"
#include "robot/temp_files.h"

namespace refinery {
namespace {

Eigen::VectorXd stateOf(const RobotModel& robot, const std::string& group,
                        const std::string& state) {
  RobotState s(std::shared_ptr<const RobotModel>(&robot, [](const RobotModel*) {}));
  for (const auto& [variable, value] : robot.groupState(group, state))
    s.setPosition(variable, value);
  return s.groupPositions(robot.group(group));
}

TEST(BaseMotionArms, ArmsTuckAndCarryWhileTheBaseMoves) {
  const RunConfig config =
      RunConfig::load(test::sourceDir() / "examples/pick_place/two_tables.yaml");
  PluginLoader loader(test::buildTreePlugins());
  Pipeline session(config, loader);
  const std::uint64_t seed = 1;
  const std::unique_ptr<DomainProblem> problem = session.problem(seed);
  const RunOutcome outcome = session.run(*problem, seed, Deadline::never());
  ASSERT_TRUE(outcome.solved) << outcome.status << ": " << outcome.message;

  const RobotModel& robot = outcome.initial_state->robot.model();
  int base_motions = 0;
  int carrying = 0;
  for (std::size_t i = 0; i < outcome.trajectories.size(); ++i) {
    const Trajectory& t = outcome.trajectories[i];
    if (t.phase != "base") continue;
    ++base_motions;
    ASSERT_TRUE(t.start);
    for (const std::string arm : {"left_arm", "right_arm"}) {
      const Eigen::VectorXd at = t.start->robot.groupPositions(robot.group(arm));
      bool holds = false;
      for (const auto& [object, link] : t.attached)
        holds = holds || link == robot.group(arm).tip_link;
      carrying += holds ? 1 : 0;
      const Eigen::VectorXd wanted = stateOf(robot, arm, holds ? "carry" : "tucked");
      EXPECT_LT((at - wanted).cwiseAbs().maxCoeff(), 1e-9)
          << arm << " at the start of " << t.action << " should be "
          << (holds ? "carry" : "tucked");
    }
    // Just before: the arms that moved there; just after: the free arms unfolding.
    ASSERT_GT(i, 0u);
    EXPECT_TRUE(outcome.trajectories[i - 1].phase == "tuck" ||
                outcome.trajectories[i - 1].phase == "carry")
        << outcome.trajectories[i - 1].phase;
    ASSERT_LT(i + 1, outcome.trajectories.size());
    EXPECT_EQ(outcome.trajectories[i + 1].phase, "untuck");
  }
  EXPECT_GE(base_motions, 1);
  EXPECT_GE(carrying, 1) << "the mug is carried to the shelf's table";

  test::expectValidInBothPlugins(session, *problem, outcome);
}

TEST(BaseMotionArms, AStateTheSrdfLacksIsALocatedConfigError) {
  test::TempDir dir;
  const auto file = dir.write(
      "run.yaml",
      "robot: " + (test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf").string() +
          "\ndomain: {plugin: pick_place, base_motion_arms: {free: tucked, holding: hug}}\n"
          "problem: {scenario: paper, number: 1}\n");
  const RunConfig config = RunConfig::load(file);
  PluginLoader loader(test::buildTreePlugins());
  try {
    Pipeline session(config, loader);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("base_motion_arms.holding"), std::string::npos) << m;
    EXPECT_NE(m.find("no group_state 'hug' for the group 'left_arm'"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace refinery
