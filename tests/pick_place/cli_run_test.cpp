// `refinery run` end to end: the executable, the plugins, the JSON it writes, and its
// exit codes (0 solved, 1 not solved, 2 bad input).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "robot/temp_files.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

std::string run(const std::string& arguments) {
  return quoted(test::cliPath()) + " run " + arguments;
}

fs::path example(const std::string& name) {
  return test::sourceDir() / "examples/pick_place" / name;
}

/// A run config for the temporary folder: the example's robot by absolute path, the pick-place
/// domain, then `rest`.
std::string config(const std::string& rest, const std::string& robot = "") {
  const fs::path examples = test::sourceDir() / "examples";
  return "robot: " +
         (robot.empty() ? (examples / "models/pr2_lite/pr2_lite.urdf").string() : robot) +
         "\n"
         "domain: {plugin: pick_place}\n" +
         rest;
}

TEST(CliRun, ScenarioOneSolvesValidatesAndWritesJson) {
  test::TempDir dir;
  const fs::path out = dir.path() / "out.json";
  const auto result = test::runCommand(
      run(quoted(example("scenario1.yaml")) + " --validate-with fcl --json " + quoted(out)));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("status: solved"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("validated with fcl: yes"), std::string::npos) << result.output;

  std::ifstream in(out);
  ASSERT_TRUE(in) << out;
  const nlohmann::json json = nlohmann::json::parse(in);
  for (const char* key : {"solved", "status", "plan", "task_plans", "wall_time_s",
                          "final_refinement", "parameters", "trajectories", "validated"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["solved"], true);
  EXPECT_EQ(json["validated"], true);
  EXPECT_EQ(json["validated_with"], "fcl");
  EXPECT_EQ(json["status"], "solved");
  EXPECT_GE(json["task_plans"].get<int>(), 1);
  EXPECT_GE(json["wall_time_s"].get<double>(), 0.0);
  ASSERT_TRUE(json["plan"].is_array());
  ASSERT_GE(json["plan"].size(), 2u);
  EXPECT_EQ(json["plan"].back().get<std::string>().rfind("(putdown ", 0), 0u) << json["plan"];
  const auto& stats = json["final_refinement"];
  for (const char* key : {"mp_calls", "mp_time_s", "iterations", "ik_calls", "samples"}) {
    EXPECT_TRUE(stats.contains(key)) << key;
  }
  EXPECT_GE(stats["mp_calls"].get<int>(), 2);
  EXPECT_GE(stats["samples"].get<int>(), 2);
  EXPECT_GE(stats["ik_calls"].get<int>(), stats["samples"].get<int>());
  EXPECT_TRUE(json["parameters"].contains("gp_can1_left") ||
              json["parameters"].contains("gp_can1_right"))
      << json["parameters"];
  ASSERT_TRUE(json["trajectories"].is_array());
  EXPECT_EQ(json["trajectories"].size(), 3 * json["plan"].size());
  for (const auto& t : json["trajectories"]) {
    for (const char* key : {"action", "group", "joint_names", "waypoints"}) {
      EXPECT_TRUE(t.contains(key)) << key;
    }
    ASSERT_FALSE(t["waypoints"].empty());
    for (const auto& w : t["waypoints"]) EXPECT_EQ(w.size(), t["joint_names"].size());
  }
}

TEST(CliRun, ScenarioFourWithCardinalPutdownsIsNotSolved) {
  // The hand-coded putdowns approach the square only from the four cardinal directions,
  // where scenario 4's fixed posts stand; replanning cannot move them. (It fails with the
  // config's default seed 1, in about a second.)
  test::TempDir dir;
  const fs::path out = dir.path() / "out.json";
  const auto result =
      test::runCommand(run(quoted(example("scenario4.yaml")) + " --json " + quoted(out)));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("status: refinement_failed"), std::string::npos) << result.output;
  std::ifstream in(out);
  ASSERT_TRUE(in) << out;
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["solved"], false);
  EXPECT_EQ(json["status"], "refinement_failed");
  EXPECT_GE(json["task_plans"].get<int>(), 2);  // it replanned before giving up
  EXPECT_TRUE(json["trajectories"].empty());
  // The history: a record per symbolic plan, each failure named with what it raised.
  const auto& history = json["history"];
  ASSERT_TRUE(history.is_array());
  ASSERT_EQ(history.size(), json["task_plans"].get<std::size_t>());
  for (const auto& record : history) {
    for (const char* key : {"plan_length", "facts_given", "reused", "fact_reset"})
      EXPECT_TRUE(record.contains(key)) << key << " in " << record;
    if (record["fact_reset"] == false) {
      EXPECT_GE(record["plan_length"].get<int>(), 2) << record;
      EXPECT_TRUE(record.contains("failed_step")) << record;  // it never solved
    }
  }
  EXPECT_EQ(history[0]["facts_given"], 0);
}

TEST(CliRun, UnknownConfigKeyExitsTwoNamingTheLine) {
  test::TempDir dir;
  const fs::path file =
      dir.write("run.yaml", config("problem: {scenario: paper, number: 1}\n"
                                   "seed: 1\n"
                                   "refinment: {algorithm: randomized}\n"));  // line 5
  const auto result = test::runCommand(run(quoted(file)));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("refinery: error:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("run.yaml:5"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("refinment"), std::string::npos) << result.output;
}

TEST(CliRun, UnknownProblemKeyExitsTwoNamingIt) {
  test::TempDir dir;
  const fs::path file =
      dir.write("run.yaml", config("problem: {scenario: paper, number: 1, colour: red}\n"));
  const auto result = test::runCommand(run(quoted(file)));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("run.yaml:3"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("colour"), std::string::npos) << result.output;
}

TEST(CliRun, MissingRobotFileExitsTwo) {
  test::TempDir dir;
  const fs::path missing = dir.path() / "no_such_robot.urdf";
  const fs::path file =
      dir.write("run.yaml", config("problem: {scenario: paper, number: 1}\n", missing.string()));
  const auto result = test::runCommand(run(quoted(file)));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no_such_robot.urdf"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace refinery

namespace refinery {
namespace {

/// `refinery run CONFIG --validate-with fcl`: solved and validated.
void expectSolvesAndValidates(const fs::path& config) {
  const auto result = test::runCommand(run(quoted(config) + " --validate-with fcl"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("status: solved"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("validated with fcl: yes"), std::string::npos) << result.output;
}

TEST(CliRunDomains, SetTheTableWithThreePlacementsSolvesAndValidates) {
  expectSolvesAndValidates(example("set_table.yaml"));
}

// A fixed-base, one-armed robot: no base motion, one grasp and one putdown type, a hand
// that approaches along its z axis.
TEST(CliRunDomains, APandaPicksPastObstructionsAndStacksATower) {
  for (const fs::path& config :
       {example("panda_tabletop.yaml"), test::sourceDir() / "examples/stack/panda_tower.yaml"}) {
    expectSolvesAndValidates(config);
    const auto result = test::runCommand(run(quoted(config)));
    EXPECT_EQ(result.output.find("move-base"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("bp_start"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("grasp_pose_arm"), std::string::npos) << result.output;
  }
}

// The generators on a fixed-base, one-armed robot: the Panda starts `ready`, with no base pose,
// and `layout: reach` lowers the table to its shoulder and puts the can (the blocks) where its
// arm reaches; paper scenario 1 and a tower, solved and valid in FCL too.
TEST(CliRunDomains, APandaSolvesTheGeneratorsWithTheReachLayout) {
  for (const fs::path& config : {example("panda_scenario1_reach.yaml"),
                                 test::sourceDir() / "examples/stack/panda_tower_reach.yaml"}) {
    expectSolvesAndValidates(config);
  }
}

// The real PR2 as shipped (examples/models/pr2: meshes, MoveIt-style SRDF), in the paper's
// scenario 1 with the table placed from its arms' reach: solved, and valid in FCL too.
TEST(CliRunDomains, TheRealPr2SolvesPaperScenarioOne) {
  const fs::path config = example("pr2/scenario1.yaml");
  expectSolvesAndValidates(config);
}

// Scenario 5 on the real PR2: it starts out of reach and drives to the table with its arms
// untucked, to a base pose of the configs' wider square (`base_square: 1.8`).
TEST(CliRunDomains, TheRealPr2DrivesToTheTableInPaperScenarioFive) {
  const fs::path config = example("pr2/scenario5.yaml");
  expectSolvesAndValidates(config);
  const auto result = test::runCommand(run(quoted(config)));
  EXPECT_NE(result.output.find("(move-base bp_start bp_can1)"), std::string::npos) << result.output;
}

TEST(CliRunDomains, AThreeBlockTowerOfTheStackDomainSolvesAndValidates) {
  expectSolvesAndValidates(test::sourceDir() / "examples/stack/three_blocks.yaml");
  expectSolvesAndValidates(test::sourceDir() / "examples/stack/tower.yaml");
}

TEST(CliRunDomains, AGoalOutOfReachMovesTheBaseWithoutAFlag) {
  const fs::path config = example("two_tables.yaml");
  std::ifstream in(config);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(text.str().find("base_motion:"), std::string::npos);
  const auto result = test::runCommand(run(quoted(config) + " --validate-with fcl"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("(move-base bp_start bp_shelf_spot)"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("validated with fcl: yes"), std::string::npos) << result.output;
}

TEST(CliRunDomains, CheckSaysWhatEachParameterTypeMeans) {
  // The domain's declaration (ParameterTypeInfo: role, coordinates, frame), one line a type.
  const auto result =
      test::runCommand(quoted(test::cliPath()) + " check " +
                       quoted(test::sourceDir() / "examples/pick_place/scenario1.yaml"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("parameter type base_pose (role base): x (m), y (m); origin at the "
                               "target's centre"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("parameter type grasp_pose_left (role grasp): x (m), y (m), z (m)"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("parameter type putdown_pose_right (role place)"), std::string::npos)
      << result.output;
}

TEST(CliRunDomains, AWalledInObjectExitsTwoNamingIt) {
  const fs::path config = test::sourceDir() / "tests/pick_place/data/run_walled_in.yaml";
  // `check` refuses what `run` refuses.
  for (const std::string command : {"run", "check"}) {
    const auto result =
        test::runCommand(quoted(test::cliPath()) + " " + command + " " + quoted(config));
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("run_walled_in.yaml:4:"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("object 'can1' cannot be reached from anywhere"),
              std::string::npos)
        << result.output;
  }
}

TEST(CliRunDomains, FixedWallsThatMeetAreNoStartCollision) {
  const fs::path config = test::sourceDir() / "tests/pick_place/data/run_walled_room.yaml";
  expectSolvesAndValidates(config);
}

// The real PR2 with MoveIt's SRDF as it is: its arms are found (end effectors without
// parent_group); the generators start each arm in its first state (`tuck_left_arm`, ...),
// which self-collide, and `arm_state: untucked`, which that SRDF lacks: both exit 2, naming
// the key and the element to add.
TEST(CliRunDomains, RealPr2WithItsOwnSrdfNamesTheMissingState) {
  REFINERY_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string robot = "robot: " + (test::sharedDataDir() / "robots/pr2/pr2.urdf").string() +
                            "\ndomain: {plugin: pick_place}\n";
  const std::string samplers =
      "plugins:\n  samplers:\n    grasp_pose: {plugin: baseline}\n"
      "    putdown_pose: {plugin: baseline}\n    base_pose: {plugin: baseline}\n";
  const auto first =
      dir.write("first.yaml", robot + "problem: {scenario: paper, number: 1}\n" + samplers);
  // Its only states are its tuck states, which collide under convex hulls: exit 2 from
  // check and run alike, naming them and the state to add.
  for (const std::string command : {"check", "run"}) {
    const auto started =
        test::runCommand(quoted(test::cliPath()) + " " + command + " " + quoted(first));
    EXPECT_EQ(started.exit_code, 2) << started.output;
    EXPECT_NE(started.output.find("first.yaml:3:"), std::string::npos) << started.output;
    EXPECT_NE(started.output.find("the generated start is in self-collision"), std::string::npos)
        << started.output;
    EXPECT_NE(started.output.find("'tuck_left_arm'"), std::string::npos) << started.output;
    EXPECT_NE(started.output.find("<group_state name=\"untucked\""), std::string::npos)
        << started.output;
  }
  const auto config =
      dir.write("pr2.yaml",
                robot + "problem: {scenario: paper, number: 1, arm_state: untucked}\n" + samplers);
  const auto result = test::runCommand(run(quoted(config)));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("pr2.yaml:3:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("problem.arm_state"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("pr2.srdf: group 'right_arm' has no group_state 'untucked'"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("add <group_state name=\"untucked\" group=\"right_arm\">"),
            std::string::npos)
      << result.output;
}

// A URDF whose SRDF is elsewhere: `srdf:` names it; without it the robot has no arms.
TEST(CliRunDomains, TheConfigNamesTheSrdf) {
  test::TempDir dir;
  fs::copy_file(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf",
                dir.path() / "robot.urdf");
  const std::string body =
      "domain: {plugin: pick_place}\nproblem: {scenario: paper, number: 1}\n"
      "plugins:\n  samplers:\n    grasp_pose: {plugin: baseline}\n"
      "    putdown_pose: {plugin: baseline}\n    base_pose: {plugin: baseline}\n";
  const auto without = dir.write("without.yaml", "robot: robot.urdf\n" + body);
  const auto with = dir.write(
      "with.yaml", "robot: robot.urdf\nsrdf: " +
                       (test::sourceDir() / "examples/models/pr2_lite/pr2_lite.srdf").string() +
                       "\n" + body);
  const auto check = [](const fs::path& config) {
    return test::runCommand(quoted(test::cliPath()) + " check " + quoted(config));
  };
  const auto no_srdf = check(without);
  EXPECT_EQ(no_srdf.exit_code, 2) << no_srdf.output;
  EXPECT_NE(no_srdf.output.find("no arm found"), std::string::npos) << no_srdf.output;
  const auto named = check(with);
  EXPECT_EQ(named.exit_code, 0) << named.output;
}

}  // namespace
}  // namespace refinery
