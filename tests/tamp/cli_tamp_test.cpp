// The TAMP problems of examples/tamp/ end to end (`refinery run ... --validate-with fcl
// --json`): what the pick-place and stack domains could not do before base poses were
// facts for every target, the idle arm moved out of the way and names kept their case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

struct TampRun {
  int exit_code = -1;
  std::string output;
  nlohmann::json json;
  /// The plan's steps as text, "(grasp left cup gp_cup_left bp_cup)".
  std::vector<std::string> plan() const {
    std::vector<std::string> steps;
    for (const auto& step : json["plan"]) steps.push_back(step.get<std::string>());
    return steps;
  }
  bool planHas(const std::string& prefix) const {
    for (const auto& step : plan())
      if (step.rfind(prefix, 0) == 0) return true;
    return false;
  }
};

/// `refinery run CONFIG --seed SEED --validate-with fcl --json FILE`.
TampRun runTamp(const fs::path& config, int seed) {
  test::TempDir dir;
  const fs::path out = dir.path() / "run.json";
  TampRun run;
  const auto result =
      test::runCommand(quoted(test::cliPath()) + " run " + quoted(config) + " --seed " +
                       std::to_string(seed) + " --validate-with fcl --json " + quoted(out));
  run.exit_code = result.exit_code;
  run.output = result.output;
  std::ifstream in(out);
  if (in) run.json = nlohmann::json::parse(in);
  return run;
}

fs::path example(const std::string& name) {
  return test::sourceDir() / "examples/tamp" / name;
}

void expectSolvedAndValid(const TampRun& run) {
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.json["status"], "solved") << run.output;
  EXPECT_EQ(run.json["validated"], true) << run.output;
  EXPECT_EQ(run.json["validated_with"], "fcl");
}

// Six objects at a table 2 m ahead of the robot: nothing is in reach from the start, so
// the plan drives, and every object ends on its mat.
TEST(CliTamp, SettingATableTwoMetresAwayDrivesThereAndPlacesAllSix) {
  const TampRun run = runTamp(example("set_table_far.yaml"), 1);
  expectSolvedAndValid(run);
  EXPECT_TRUE(run.planHas("(move-base bp_start ")) << run.output;
  for (const char* object : {"cup", "bowl", "jar", "glass", "mug", "bottle"}) {
    bool placed = false;
    for (const auto& step : run.plan()) {
      placed |= step.find(std::string(" ") + object + " ") != std::string::npos &&
                step.find(std::string(" ") + object + "_mat ") != std::string::npos &&
                step.rfind("(putdown ", 0) == 0;
    }
    EXPECT_TRUE(placed) << object << " is put on no mat:\n" << run.output;
  }
}

// Two cans that must trade places: one waits on the stash (or in the other hand) while the
// other moves, so the plan takes a can out of a goal region before another goes in.
TEST(CliTamp, TwoCansSwapPlaces) {
  const TampRun run = runTamp(example("swap.yaml"), 1);
  expectSolvedAndValid(run);
  const auto plan = run.plan();
  int can1_to_b = -1, can2_to_a = -1, can1_lifted = -1;
  for (int i = 0; i < static_cast<int>(plan.size()); ++i) {
    const std::string& step = plan[i];
    if (step.rfind("(putdown ", 0) == 0 && step.find(" can1 ") != std::string::npos &&
        step.find(" spot_b ") != std::string::npos)
      can1_to_b = i;
    if (step.rfind("(putdown ", 0) == 0 && step.find(" can2 ") != std::string::npos &&
        step.find(" spot_a ") != std::string::npos)
      can2_to_a = i;
    if (step.rfind("(grasp ", 0) == 0 && step.find(" can1 ") != std::string::npos &&
        can1_lifted < 0)
      can1_lifted = i;
  }
  ASSERT_GE(can1_to_b, 0) << run.output;
  ASSERT_GE(can2_to_a, 0) << run.output;
  // can2 goes into spot_a only once can1 has left it.
  EXPECT_LT(can1_lifted, can2_to_a) << run.output;
}

// The Sussman anomaly: C on A, goal A on B on C. C must come off A first and the greedy
// subgoal (A on B) undone or avoided; the plan and the JSON spell A, B and C as the scene.
TEST(CliTamp, TheSussmanAnomalyWithCapitalNamesSolves) {
  const TampRun run = runTamp(example("sussman.yaml"), 1);
  expectSolvedAndValid(run);
  EXPECT_TRUE(run.planHas("(stack ")) << run.output;
  bool a_on_b = false, b_on_c = false;
  for (const auto& step : run.plan()) {
    EXPECT_EQ(step.find(" a "), std::string::npos) << step;  // never lower-cased
    a_on_b |= step.rfind("(stack ", 0) == 0 && step.find(" A ") != std::string::npos &&
              step.find(" B ") != std::string::npos;
    b_on_c |= step.rfind("(stack ", 0) == 0 && step.find(" B ") != std::string::npos &&
              step.find(" C ") != std::string::npos;
  }
  EXPECT_TRUE(a_on_b) << run.output;
  EXPECT_TRUE(b_on_c) << run.output;
  EXPECT_NE(run.output.find("gp_C_"), std::string::npos) << run.output;
}

// No plan can put a wider object onto a narrower one: exit 1 at once (valid input, no
// solution), the message naming the goal fact and why; `check` passes the config (it is
// no bad input) and says the same in its note.
TEST(CliTamp, AGoalNoPlanReachesIsExplained) {
  const fs::path config = test::sourceDir() / "tests/tamp/data/wide_on_narrow.yaml";
  const TampRun run = runTamp(config, 1);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("no symbolic plan"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(on Big Small): Big (radius 0.050 m) is wider than Small"),
            std::string::npos)
      << run.output;
  const auto check = test::runCommand(quoted(test::cliPath()) + " check " + quoted(config));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("note: no symbolic plan"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("(on Big Small): Big (radius 0.050 m) is wider than Small"),
            std::string::npos)
      << check.output;
}

// A tower on a table out of reach from the start, whose bottom block stands in no region:
// what is stacked onto the moved green is reached as blue is, where blue stands. Before
// `above` could name an object this had no plan. `check --pddl` writes the task the
// planner is given, and `refinery plan` solves it as the run does.
TEST(CliTamp, ATowerIsBuiltOnABlockThatStandsInNoRegion) {
  const fs::path config = test::sourceDir() / "tests/tamp/data/far_tower.yaml";
  const TampRun run = runTamp(config, 1);
  expectSolvedAndValid(run);
  int green_on_blue = -1, red_on_green = -1;
  const auto plan = run.plan();
  for (int i = 0; i < static_cast<int>(plan.size()); ++i) {
    if (plan[i].rfind("(stack ", 0) != 0) continue;
    if (plan[i].find(" green ") != std::string::npos && plan[i].find(" blue ") != std::string::npos)
      green_on_blue = i;
    if (plan[i].find(" red ") != std::string::npos && plan[i].find(" green ") != std::string::npos)
      red_on_green = i;
  }
  ASSERT_GE(green_on_blue, 0) << run.output;
  EXPECT_GT(red_on_green, green_on_blue) << run.output;
  EXPECT_TRUE(run.planHas("(move-base bp_start ")) << run.output;

  test::TempDir dir;
  const fs::path prefix = dir.path() / "far";
  const auto check = test::runCommand(quoted(test::cliPath()) + " check " + quoted(config) +
                                      " --pddl " + quoted(prefix));
  ASSERT_EQ(check.exit_code, 0) << check.output;
  const auto solved =
      test::runCommand(quoted(test::cliPath()) + " plan " + quoted(dir.path() / "far-domain.pddl") +
                       " " + quoted(dir.path() / "far-problem.pddl"));
  EXPECT_EQ(solved.exit_code, 0) << solved.output;
  EXPECT_NE(solved.output.find("(stack left red pd_green_left green "), std::string::npos)
      << solved.output;
}

}  // namespace
}  // namespace refinery
