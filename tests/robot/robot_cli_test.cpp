// `refinery robot`: text and JSON descriptions, the self-collision line, --generate-srdf,
// and bad input (exit 2, one line naming the file).
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "../support/run_command.h"
#include "../support/test_support.h"
#include "temp_files.h"

namespace refinery {
namespace {

std::string pr2Lite() {
  return (test::sourceDir() / "examples" / "models" / "pr2_lite" / "pr2_lite.urdf").string();
}

std::string cli() {
  return test::cliPath().string();
}

bool bulletBuilt() {
  return std::filesystem::exists(std::filesystem::path(REFINERY_PLUGIN_DIR) /
                                 "librefinery_bullet_collision.so");
}

nlohmann::json runJson(const std::string& args) {
  const auto r = test::runCommand(cli() + " robot " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return nlohmann::json::parse(r.output);
}

TEST(RobotCli, Pr2LiteText) {
  const auto r = test::runCommand(cli() + " robot " + pr2Lite());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* expected :
       {"robot pr2_lite", "pr2_lite.srdf", "l_gripper_tool_frame", "torso_lift_joint",
        "prismatic  [0, 0.33]", "r_gripper_r_finger_joint", "mimics r_gripper_l_finger_joint",
        "base: x y theta", "left_arm [torso_lift_link -> l_gripper_tool_frame]",
        "left_eef: group left_gripper", "disabled collision pairs: ",
        "left: group left_arm, tool frame l_gripper_tool_frame, approach +x"}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << " in\n" << r.output;
  }
  if (bulletBuilt()) {
    EXPECT_NE(r.output.find("self-collision at the default state: none (bullet)"),
              std::string::npos)
        << r.output;
  }
}

TEST(RobotCli, Pr2LiteJsonAndTuckedState) {
  const auto j = runJson(pr2Lite() + " --state arms:tucked");
  ASSERT_TRUE(j["links"].is_array());
  ASSERT_TRUE(j["joints"].is_array());
  EXPECT_EQ(j["links"].size(), 33u);
  EXPECT_EQ(j["variables"].size(), 20u);
  std::set<std::string> groups;
  for (const auto& g : j["groups"]) groups.insert(g["name"].get<std::string>());
  for (const char* g :
       {"left_arm", "right_arm", "base", "torso", "left_gripper", "right_gripper"}) {
    EXPECT_EQ(groups.count(g), 1u) << g;
  }
  bool torso = false;
  for (const auto& joint : j["joints"]) {
    if (joint["name"] != "torso_lift_joint") continue;
    torso = true;
    EXPECT_EQ(joint["type"], "prismatic");
    EXPECT_DOUBLE_EQ(joint["limits"]["upper"].get<double>(), 0.33);
  }
  EXPECT_TRUE(torso);
  EXPECT_GT(j["disabled_pairs"].get<int>(), 20);
  ASSERT_EQ(j["arms"].size(), 2u);
  EXPECT_EQ(j["arms"][1]["tool_frame"], "r_gripper_tool_frame");
  EXPECT_EQ(j["arms"][1]["approach_axis"], "+x");
  if (bulletBuilt()) {
    EXPECT_TRUE(j["self_collision"]["checked"].get<bool>());
    EXPECT_FALSE(j["self_collision"]["in_collision"].get<bool>()) << j["self_collision"].dump();
  } else {
    EXPECT_FALSE(j["self_collision"]["checked"].get<bool>());
  }
}

TEST(RobotCli, Pr2LiteFreeOfSelfCollisionInItsNamedStates) {
  if (!bulletBuilt()) GTEST_SKIP() << "the bullet collision plugin is not built";
  for (const std::string states :
       {"--state arms:untucked", "--state left_arm:tucked --state right_arm:untucked",
        "--state arms:tucked --state torso:up --state left_gripper:open --state right_gripper:open",
        "--state arms:untucked --state torso:up --state left_gripper:closed"}) {
    const auto j = runJson(pr2Lite() + " " + states);
    EXPECT_TRUE(j["self_collision"]["checked"].get<bool>());
    EXPECT_FALSE(j["self_collision"]["in_collision"].get<bool>())
        << states << ": " << j["self_collision"].dump();
  }
}

TEST(RobotCli, NoCollisionPluginFound) {
  const auto r = test::runCommand(cli() + " robot " + pr2Lite() + " --collision no_such_plugin");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("self-collision: not checked (no collision plugin found)"),
            std::string::npos)
      << r.output;
}

TEST(RobotCli, GenerateSrdf) {
  if (!bulletBuilt()) GTEST_SKIP() << "the bullet collision plugin is not built";
  test::TempDir dir;
  const auto out = dir.path() / "gen.srdf";
  const auto r = test::runCommand(cli() + " robot " + pr2Lite() + " --generate-srdf " +
                                  out.string() + " --samples 300");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("disabled pairs"), std::string::npos) << r.output;
  const auto j = runJson(pr2Lite() + " --srdf " + out.string());
  EXPECT_GT(j["disabled_pairs"].get<int>(), 20);  // at least the adjacent pairs
  EXPECT_EQ(j["groups"].size(), 8u);              // groups kept from pr2_lite.srdf
}

TEST(RobotCli, BadUrdfExitsTwoWithOneLineNamingTheFile) {
  test::TempDir dir;
  const auto bad = dir.write("bad_robot.urdf", "<robot name='x'><link name='a'></robot");
  for (const std::string& file : {bad.string(), std::string("/nonexistent/ghost.urdf")}) {
    const auto r = test::runCommand(cli() + " robot " + file);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;  // one line
  }
}

TEST(RobotCli, RealPr2JsonWithMeshes) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto j = runJson((test::sharedDataDir() / "robots" / "pr2" / "pr2.urdf").string());
  EXPECT_EQ(j["name"], "pr2");
  EXPECT_EQ(j["disabled_pairs"].get<int>(), 871);
  int meshes = 0;
  for (const auto& link : j["links"])
    for (const auto& s : link["collision"])
      if (s["type"] == "mesh" && s["triangles"].get<int>() > 0) ++meshes;
  EXPECT_GT(meshes, 30);
  if (bulletBuilt()) {
    EXPECT_FALSE(j["self_collision"]["in_collision"].get<bool>());
  }
}

// The real PR2 as shipped (examples/models/pr2, no shared data needed): its meshes load,
// its SRDF gives two arms on the gripper tool frames, a planar base, and `untucked` (where
// every generated scenario starts) is free of self-collision under the convex hulls every
// run uses, torso up or down. (Its `tucked` and `carry` are not: PROVENANCE.md.)
TEST(RobotCli, ShippedPr2LoadsWithItsArmsAndCollisionFreeStates) {
  const std::string urdf =
      (test::sourceDir() / "examples" / "models" / "pr2" / "pr2.urdf").string();
  const auto j = runJson(urdf + " --state arms:untucked --state torso:up");
  EXPECT_EQ(j["name"], "pr2");
  EXPECT_GT(j["disabled_pairs"].get<int>(), 100);
  const std::string text = j.dump();
  for (const char* expected : {"l_gripper_tool_frame", "r_gripper_tool_frame", "world_joint"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected;
  if (!bulletBuilt()) GTEST_SKIP() << "the bullet collision plugin is not built";
  for (const std::string states :
       {"--state arms:untucked --state torso:up", "--state arms:untucked"}) {
    const auto k = runJson(urdf + " " + states);
    EXPECT_FALSE(k["self_collision"]["in_collision"].get<bool>())
        << states << ": " << k["self_collision"].dump();
  }
}

TEST(RobotCli, Panda) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto r =
      test::runCommand(cli() + " robot " +
                       (test::sharedDataDir() / "robots" / "franka_panda" / "panda.urdf").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("panda_joint7"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("panda_link7"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace refinery
