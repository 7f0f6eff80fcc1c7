// `refinery motion`: one query in a MoveIt PlanningScene from a MoveIt MotionPlanRequest
// (examples/motion), re-checked in FCL; the exit codes of bad input (2) and of a query
// with no solution (1).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "replay_page_data.h"
#include "robot/temp_files.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

std::string motionCommand(const std::string& args) {
  const auto examples = test::sourceDir() / "examples";
  return "'" + test::cliPath().string() + "' motion --robot '" +
         (examples / "models/panda/panda.urdf").string() + "' --scene '" +
         (examples / "motion/panda_pillar_scene.yaml").string() + "' " + args;
}

std::string request() {
  return "'" + (test::sourceDir() / "examples/motion/panda_pillar_request.yaml").string() + "'";
}

TEST(CliMotion, PlansTheRequestAroundThePillarAndFclFindsThePathFree) {
  test::TempDir dir;
  const auto json_path = dir.path() / "motion.json";
  const auto config = test::sourceDir() / "examples/motion/motion.yaml";
  const auto result = test::runCommand(
      motionCommand("--request " + request() + " --group arm --config '" + config.string() +
                    "' --validate-with fcl --json '" + json_path.string() + "'"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("validated with fcl: yes"), std::string::npos) << result.output;
  std::ifstream in(json_path);
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["status"], "solved");
  EXPECT_EQ(json["validated"], true);
  EXPECT_EQ(json["variables"].size(), 7u);
  const auto& path = json["path"];
  // The pillar stands on the straight line: the path needs a waypoint beside it.
  ASSERT_GE(path.size(), 3u);
  EXPECT_NEAR(path.front()[0].get<double>(), -0.8, 1e-9);  // the request's start
  EXPECT_NEAR(path.back()[0].get<double>(), 0.8, 1e-9);    // and its goal
  EXPECT_GT(json["path_length"].get<double>(), 1.6);       // at least joint 1's turn
}

TEST(CliMotion, HtmlReplaysThePathInTheScene) {
  test::TempDir dir;
  const auto html = dir.path() / "motion.html";
  const auto result = test::runCommand(
      motionCommand("--request " + request() + " --group arm --html '" + html.string() + "'"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json data = test::replayPageData(test::readTextFile(html));
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["solved"], true);
  EXPECT_EQ(data["plan"], nlohmann::json::array({"(motion arm)"}));
  ASSERT_EQ(data["steps"].size(), 1u);
  EXPECT_EQ(data["steps"][0]["action"], "(motion arm)");
  // The path is timed (at rest at both ends): some seconds of frames, every 0.05 s.
  const double duration = data["steps"][0]["end"].get<double>();
  EXPECT_GT(duration, 0.5);
  EXPECT_GE(data["frames"]["count"].get<double>(), duration / 0.05);
  bool pillar = false;
  for (const auto& body : data["scene"]["bodies"]) pillar = pillar || body["name"] == "pillar";
  EXPECT_TRUE(pillar) << data["scene"].dump().substr(0, 300);
}

TEST(CliMotion, ARequestGroupTheRobotLacksIsBadInputNamingTheFix) {
  const auto result = test::runCommand(motionCommand("--request " + request()));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("has no group 'panda_arm' (groups: arm, hand); map the request's "
                               "group with --group"),
            std::string::npos)
      << result.output;
}

TEST(CliMotion, AGoalInsideThePillarHasNoSolution) {
  // The "ready" pose facing straight ahead puts the hand into the pillar.
  const auto result =
      test::runCommand(motionCommand("--group arm --start -0.8,-0.785,0,-2.356,0,1.571,0.785 "
                                     "--goal 0,-0.785,0,-2.356,0,1.571,0.785"));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("status: invalid_goal"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("panda_hand <-> pillar"), std::string::npos) << result.output;
}

TEST(CliMotion, AGoalOutsideTheJointLimitsIsBadInput) {
  const auto result = test::runCommand(motionCommand("--group arm --goal 0,0,0,2.356,0,1.5,0.8"));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("panda_joint4 = 2.356 is outside its limits"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace refinery
