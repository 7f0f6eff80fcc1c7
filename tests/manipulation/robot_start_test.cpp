// How the generators start a robot, read from its model (robot_start.h), and what the
// generators make of it on a fixed-base, one-armed robot (the Panda): no base pose, no
// torso, the table placed and lowered for its reach, scenario 5 refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "manipulation/arm_reach.h"
#include "manipulation/robot_start.h"
#include "manipulation/scenarios.h"
#include "pick_place_fixture.h"
#include "robot/temp_files.h"
#include "stack/stack_problem.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

fs::path pandaUrdf() {
  return test::sourceDir() / "examples/models/panda/panda.urdf";
}

GeneratorRobot generatorRobot(const fs::path& urdf, const RobotLoadOptions& options = {}) {
  const auto model = RobotModel::load(urdf, options);
  return GeneratorRobot{model, findArms(*model)};
}

const GeneratorRobot& panda() {
  static const GeneratorRobot robot = generatorRobot(pandaUrdf());
  return robot;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RobotStart, Pr2LiteStartsUntuckedWithItsTorsoLiftedAsBefore) {
  const RobotStart& start = test::pr2LiteStart();
  using States = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(start.arm_states, (States{{"left_arm", "untucked"}, {"right_arm", "untucked"}}));
  EXPECT_EQ(start.torso_joint, "torso_lift_joint");  // the SRDF's group `torso`
  EXPECT_EQ(start.torso, 0.3);
  EXPECT_TRUE(start.mobile_base);
  const SceneRobotInit init = sceneRobotInit(start, Eigen::Vector3d(-0.6, 0, 0));
  ASSERT_TRUE(init.base.has_value());
  EXPECT_EQ(init.base->x(), -0.6);
  ASSERT_TRUE(init.torso.has_value());
  EXPECT_EQ(*init.torso, 0.3);
}

TEST(RobotStart, APandaStartsReadyWithNoTorsoAndNoBase) {
  const RobotStart start = robotStart(panda());
  using States = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(start.arm_states, (States{{"arm", "ready"}}));
  EXPECT_EQ(start.torso_joint, "");
  EXPECT_FALSE(start.mobile_base);
  const SceneRobotInit init = sceneRobotInit(start);
  EXPECT_FALSE(init.base.has_value());
  EXPECT_FALSE(init.torso.has_value());
  // The fixed layout on a Panda: the scene gives no base, which the robot could not take.
  const auto problem =
      problemFromConfig(YAML::Load("{scenario: paper, number: 1}"), "run.yaml", ".", 1, panda());
  EXPECT_FALSE(problem.scene->robotInit().base.has_value());
  RobotState state(panda().model);
  EXPECT_NO_THROW(problem.scene->applyRobotInit(state));
}

// untucked, else ready, else the group's first state in the SRDF, else none (neutral).
TEST(RobotStart, TheStateFallsBackToTheFirstOfTheGroupThenToNone) {
  test::TempDir dir;
  const std::string srdf = readText(pandaUrdf().parent_path() / "panda.srdf");
  const std::string home = std::regex_replace(srdf, std::regex("name=\"ready\""), "name=\"home\"");
  RobotLoadOptions options;
  options.load_meshes = false;
  options.srdf = dir.write("home.srdf", home);
  EXPECT_EQ(armStartState(*generatorRobot(pandaUrdf(), options).model, "arm"), "home");
  const std::string none = std::regex_replace(
      srdf, std::regex("<group_state name=\"ready\" group=\"arm\">[\\s\\S]*?</group_state>"), "");
  ASSERT_EQ(none.find("name=\"ready\""), std::string::npos);
  options.srdf = dir.write("none.srdf", none);
  const GeneratorRobot bare = generatorRobot(pandaUrdf(), options);
  EXPECT_EQ(armStartState(*bare.model, "arm"), "");
  EXPECT_TRUE(robotStart(bare).arm_states.empty());  // the URDF's neutral position
  EXPECT_EQ(armStartState(*panda().model, "arm", "ready"), "ready");
  EXPECT_THROW(armStartState(*panda().model, "arm", "untucked"), ModelError);
}

TEST(RobotStart, ArmStateChoosesTheStateAndAMissingOneIsAnErrorAtTheKey) {
  const auto problem =
      problemFromConfig(YAML::Load("{scenario: paper, number: 2, arm_state: tucked}"), "run.yaml",
                        ".", 1, generatorRobot(test::pr2LiteUrdf()));
  using States = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(problem.scene->robotInit().group_states,
            (States{{"left_arm", "tucked"}, {"right_arm", "tucked"}}));
  const auto message = [](const std::string& yaml, const GeneratorRobot& robot) {
    return test::configErrorOf(
        [&] { problemFromConfig(YAML::Load(yaml), "run.yaml", ".", 1, robot); });
  };
  const std::string missing = message("{scenario: paper, number: 1, arm_state: untucked}", panda());
  EXPECT_NE(missing.find("run.yaml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("problem.arm_state"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no group_state 'untucked'"), std::string::npos) << missing;
  const std::string empty = message("{scenario: paper, number: 1, arm_state: ''}", panda());
  EXPECT_NE(empty.find("problem.arm_state"), std::string::npos) << empty;
  const std::string tower = test::configErrorOf([] {
    stackProblemFromConfig(YAML::Load("{scenario: tower, arm_state: carry}"), "run.yaml", ".", 1,
                           panda());
  });
  EXPECT_NE(tower.find("problem.arm_state"), std::string::npos) << tower;
}

// Scenario 5 starts the robot away from the table for the base to bring it back.
TEST(RobotStart, ScenarioFiveOnAFixedBaseRobotIsAnErrorAtTheKey) {
  const auto message = [](const std::string& yaml) {
    return test::configErrorOf(
        [&] { problemFromConfig(YAML::Load(yaml), "run.yaml", ".", 1, panda()); });
  };
  const std::string five = message("{scenario: paper, number: 5}");
  EXPECT_NE(five.find("run.yaml"), std::string::npos) << five;
  EXPECT_NE(five.find("problem.number"), std::string::npos) << five;
  EXPECT_NE(five.find("no base group"), std::string::npos) << five;
  const std::string flag = message("{scenario: obstructed_pick_place, robot_out_of_reach: true}");
  EXPECT_NE(flag.find("problem.robot_out_of_reach"), std::string::npos) << flag;
  ScenarioSpec spec = paperScenario(5, 1);
  EXPECT_THROW(generateScenario(spec, robotStart(panda())), ConfigError);
}

// The Panda's elbow offsets do not line up: its stretched length is what its joints reach,
// not the offsets' sum (1.09 m); the PR2's do, at zero.
TEST(ArmReachOfModels, TheStretchedLengthIsWhatTheJointsReach) {
  const RobotStart start = robotStart(panda());
  const ArmReach reach = armReach(startState(panda().model, start), panda().arms.front());
  EXPECT_GT(reach.length, 0.90);
  EXPECT_LT(reach.length, 1.0);
  EXPECT_NEAR(reach.shoulder.z(), 0.333, 1e-9);
  const auto pr2 = RobotModel::load(test::pr2LiteUrdf());
  const ArmReach arm = armReach(startState(pr2, test::pr2LiteStart()), findArms(*pr2).front());
  EXPECT_NEAR(arm.length, 1.001, 1e-9);
}

// `layout: reach` on a Panda: the table's top at its shoulder (0.333 m), the can and the
// blocks ahead where its arm reaches; the fixed tower is the same as without a robot.
TEST(ReachLayoutOnAPanda, TheTableIsLoweredAndPlacedForTheArm) {
  const auto problem = problemFromConfig(YAML::Load("{scenario: paper, number: 1, layout: reach}"),
                                         "run.yaml", ".", 1, panda());
  const Scene& scene = *problem.scene;
  const double top = scene.body("can1").pose.translation().z() - PaperTableLayout{}.can_height / 2;
  EXPECT_NEAR(top, 0.333, 1e-6);
  const double can_x = scene.body("can1").pose.translation().x();
  EXPECT_GT(can_x, 0.6);
  EXPECT_LT(can_x, 0.95 * 0.88 + 0.04);

  const StackProblem tower = stackProblemFromConfig(
      YAML::Load("{scenario: tower, blocks: 4, layout: reach}"), "run.yaml", ".", 2, panda());
  const Scene& blocks = *tower.base.scene;
  for (const auto& name : blocks.bodyNames(BodyKind::Movable)) {
    const Eigen::Vector3d p = blocks.body(name).pose.translation();
    EXPECT_LE(p.head<2>().norm(), 0.88 * 0.95 + 1e-6) << name;  // within the reach
    EXPECT_NEAR(p.z(), 0.333 + 0.075, 1e-6) << name;
  }
  EXPECT_EQ(tower.base.stash_regions.size(), 2u);
  EXPECT_FALSE(blocks.robotInit().base.has_value());
  const StackProblem fixed = stackProblemFromConfig(YAML::Load("{scenario: tower, blocks: 3}"),
                                                    "run.yaml", ".", 5, panda());
  const StackProblem plain = generateTower(3, 5);
  for (const auto& name : plain.base.scene->bodyNames(BodyKind::Movable)) {
    EXPECT_TRUE(fixed.base.scene->body(name).pose.isApprox(plain.base.scene->body(name).pose))
        << name;
  }
}

}  // namespace
}  // namespace refinery
