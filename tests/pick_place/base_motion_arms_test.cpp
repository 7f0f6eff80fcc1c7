// The pick-place domain's base_motion_arms setting, on examples/pick_place/two_tables.yaml
// (a mug carried 1.6 m to another table): before each base motion the free arms tuck and
// the arm that holds the mug folds into its carry pose; after it the free arms unfold to
// where they were. The motion stays collision-free in both collision plugins. A state the
// SRDF lacks is a located ConfigError.
#include <gtest/gtest.h>

#include <filesystem>

#include "manipulation/pick_place_fixture.h"
#include "manipulation/valid_in_both_plugins.h"
#include "refinery/config.h"
#include "refinery/run_config.h"
#include "refinery/run_config_yaml.h"
#include "robot/temp_files.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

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

// MoveIt's SRDFs name their states per arm (tuck_left_arm, tuck_right_arm): each of `free`
// and `holding` may map every arm group to its own state. Naming pr2_lite's `tucked` and
// `carry` per arm gives the very run the one-name form gives.
TEST(BaseMotionArms, StatesMayBeNamedPerArm) {
  const fs::path example = test::sourceDir() / "examples/pick_place/two_tables.yaml";
  // The example as it is, and with its setting rewritten per arm (read as if from the
  // example's own file, so that its relative paths resolve as they do there).
  YAML::Node per_arm = loadYamlFile(example);
  ASSERT_EQ(per_arm["domain"]["base_motion_arms"]["free"].as<std::string>(), "tucked");
  ASSERT_EQ(per_arm["domain"]["base_motion_arms"]["holding"].as<std::string>(), "carry");
  per_arm["domain"]["base_motion_arms"] = YAML::Load(
      "{free: {left_arm: tucked, right_arm: tucked}, "
      "holding: {left_arm: carry, right_arm: carry}}");
  PluginLoader loader(test::buildTreePlugins());
  const auto runOf = [&](const RunConfig& config) {
    Pipeline session(config, loader);
    const std::unique_ptr<DomainProblem> problem = session.problem(1);
    return session.run(*problem, 1, Deadline::never());
  };
  const RunOutcome one = runOf(RunConfig::load(example));
  const RunOutcome each = runOf(runConfigFromYaml(per_arm, example, true));
  ASSERT_TRUE(each.solved) << each.status << ": " << each.message;
  ASSERT_EQ(each.trajectories.size(), one.trajectories.size());
  for (std::size_t i = 0; i < one.trajectories.size(); ++i) {
    EXPECT_EQ(each.trajectories[i].phase, one.trajectories[i].phase) << i;
    EXPECT_EQ(each.trajectories[i].waypoints, one.trajectories[i].waypoints) << i;
  }
}

TEST(BaseMotionArms, APerArmMappingMustNameEveryArmAndOnlyArms) {
  test::TempDir dir;
  const std::string robot =
      "robot: " + (test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf").string() + "\n";
  const std::string problem = "problem: {scenario: paper, number: 1}\n";
  const auto errorOf = [&](const std::string& name, const std::string& setting) {
    const auto file =
        dir.write(name, robot + "domain: {plugin: pick_place, base_motion_arms: " + setting +
                            "}\n" + problem);
    PluginLoader loader(test::buildTreePlugins());
    try {
      Pipeline session(RunConfig::load(file), loader);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = errorOf("missing.yaml", "{free: {left_arm: tucked}, holding: carry}");
  EXPECT_NE(missing.find("missing.yaml:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("base_motion_arms.free"), std::string::npos) << missing;
  EXPECT_NE(missing.find("'right_arm' has none"), std::string::npos) << missing;
  const std::string stranger =
      errorOf("stranger.yaml",
              "{free: {left_arm: tucked, right_arm: tucked, torso: down}, holding: carry}");
  EXPECT_NE(stranger.find("stranger.yaml:2:"), std::string::npos) << stranger;
  EXPECT_NE(stranger.find("unknown key 'torso'"), std::string::npos) << stranger;
  const std::string when = errorOf("when.yaml", "{free: tucked, holding: carry, when: sometimes}");
  EXPECT_NE(when.find("when.yaml:2:"), std::string::npos) << when;
  EXPECT_NE(when.find("base_motion_arms.when"), std::string::npos) << when;
  EXPECT_NE(when.find("needed"), std::string::npos) << when;
  const std::string lacking =
      errorOf("lacking.yaml", "{free: {left_arm: tucked, right_arm: hug}, holding: carry}");
  EXPECT_NE(lacking.find("no group_state 'hug' for the group 'right_arm'"), std::string::npos)
      << lacking;
}

}  // namespace
}  // namespace refinery
