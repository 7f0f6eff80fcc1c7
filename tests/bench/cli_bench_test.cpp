// `refinery bench` end to end: --quick on the example config writes every file, with the
// CSV's exact header, and gives the same runs with --jobs 1 and --jobs 2 ([F8]); a bad
// bench config exits 2 with a located message; --time-limit and Ctrl-C keep what finished.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

std::string cli() {
  return test::cliPath().string();
}

std::string exampleConfig() {
  return (test::sourceDir() / "examples/bench/table1.yaml").string();
}

/// runs.jsonl without the clock's fields (MP time and wall time vary from run to run).
std::vector<nlohmann::json> runsWithoutTimes(const fs::path& dir) {
  std::vector<nlohmann::json> runs;
  for (const std::string& line : test::splitLines(test::readTextFile(dir / "runs.jsonl"))) {
    nlohmann::json json = nlohmann::json::parse(line);
    json.erase("mp_time_s");
    json.erase("wall_time_s");
    runs.push_back(json);
  }
  return runs;
}

/// table1.csv's system, scenario, solved_pct, avg_mp_calls and n_envs columns.
std::vector<std::string> csvWithoutTimes(const fs::path& dir) {
  std::vector<std::string> rows;
  for (const std::string& line : test::splitLines(test::readTextFile(dir / "table1.csv"))) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
    if (line.back() == ',') fields.emplace_back();
    if (fields.size() != 10) return {"bad line: " + line};
    rows.push_back(fields[0] + "," + fields[1] + "," + fields[2] + "," + fields[4] + "," +
                   fields[6]);
  }
  return rows;
}

TEST(CliBench, QuickWritesEveryFileAndTheSameRunsWithOneOrTwoJobs) {
  const fs::path one = test::scratchDir("cli-bench", "jobs1");
  const fs::path two = test::scratchDir("cli-bench", "jobs2");
  const auto r1 = test::runCommand(cli() + " bench " + exampleConfig() +
                                   " --quick --jobs 1 --out " + one.string());
  ASSERT_EQ(r1.exit_code, 0) << r1.output;
  const auto r2 = test::runCommand(cli() + " bench " + exampleConfig() +
                                   " --quick --jobs 2 --out " + two.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(r2.output.find("40/40"), std::string::npos) << r2.output;  // the progress bar

  for (const fs::path& dir : {one, two}) {
    for (const char* file : {"table1.md", "table1.csv", "table1.svg", "runs.jsonl"}) {
      EXPECT_TRUE(fs::is_regular_file(dir / file)) << (dir / file);
    }
    const auto csv = test::splitLines(test::readTextFile(dir / "table1.csv"));
    ASSERT_EQ(csv.size(), 1u + 4u * 5u);
    EXPECT_EQ(csv[0],
              "system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,n_envs,"
              "avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls");
    EXPECT_EQ(csv[1].rfind("B,1,", 0), 0u);
    const std::string md = test::readTextFile(dir / "table1.md");
    EXPECT_NE(md.find("| System | Scenario | % Solved | Avg MP Time (s) | Avg # MP Calls |"),
              std::string::npos);
    EXPECT_NE(md.find("| L | 4 |"), std::string::npos);
    EXPECT_NE(test::readTextFile(dir / "table1.svg").find("class=\"bar\""), std::string::npos);
    for (int scenario = 1; scenario <= 5; ++scenario) {
      EXPECT_TRUE(fs::is_regular_file(dir / "weights" /
                                      ("L_scenario" + std::to_string(scenario) + "_batch0.yaml")));
    }
    // L's five trainings (one batch per scenario): a row each, and their curves.
    const auto training = test::splitLines(test::readTextFile(dir / "training.csv"));
    ASSERT_EQ(training.size(), 1u + 5u);
    EXPECT_EQ(training[0].rfind("system,scenario,batch,seed,finished,problems_done,problems,", 0),
              0u);
    EXPECT_EQ(training[1].rfind("L,scenario 1,0,", 0), 0u) << training[1];
    EXPECT_NE(training[1].find(",true,3,3,"), std::string::npos) << training[1];  // N = 3
    const std::string svg = test::readTextFile(dir / "training.svg");
    std::size_t curves = 0;
    for (auto at = svg.find("class=\"curve\""); at != std::string::npos;
         at = svg.find("class=\"curve\"", at + 1))
      ++curves;
    EXPECT_EQ(curves, 5u * 3u);  // 5 scenarios x 3 panels, one line (L) each
  }

  const auto runs1 = runsWithoutTimes(one);
  const auto runs2 = runsWithoutTimes(two);
  ASSERT_EQ(runs1.size(), 40u);
  ASSERT_EQ(runs2.size(), 40u);
  for (std::size_t i = 0; i < runs1.size(); ++i) EXPECT_EQ(runs1[i], runs2[i]) << "run " << i;
  for (const auto& run : runs1) {
    for (const char* key :
         {"system", "scenario", "env", "env_seed", "solved", "mp_calls", "task_plans", "status",
          "straight_checks", "collision_checks", "plan_length"}) {
      EXPECT_TRUE(run.contains(key)) << key;
    }
    // A solved pick and place checked at least its four straight pieces, each of several
    // states, and its two transits' states on top.
    if (run["solved"].get<bool>()) {
      EXPECT_GE(run["plan_length"].get<int>(), 2) << run.dump();  // a grasp and a putdown
      EXPECT_GE(run["straight_checks"].get<int>(), 4) << run.dump();
      EXPECT_GT(run["collision_checks"].get<int>(), 4 * run["straight_checks"].get<int>())
          << run.dump();
    }
    EXPECT_NE(run["status"], "not_run");
  }
  // Environment seeds are shared by the systems: B's first run is L's first run's problem.
  EXPECT_EQ(runs1[0]["env_seed"], runs1[10]["env_seed"]);
  EXPECT_EQ(runs1[10]["system"], "L");
  EXPECT_EQ(csvWithoutTimes(one), csvWithoutTimes(two));
}

TEST(CliBench, ABadConfigExitsWithTwoAndALocatedMessage) {
  const fs::path dir = test::scratchDir("cli-bench", "bad");
  const std::string systems =
      "systems:\n  - {name: B, config: \"" +
      (test::sourceDir() / "examples/pick_place/scenario{N}.yaml").string() + "\"}\n";
  {
    std::ofstream(dir / "unknown.yaml") << "scenarios: [1]\n" << systems << "enviroments: 3\n";
    const auto result = test::runCommand(cli() + " bench " + (dir / "unknown.yaml").string() +
                                         " --out " + (dir / "out").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("unknown.yaml:4:"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("enviroments"), std::string::npos) << result.output;
  }
  {
    std::ofstream(dir / "missing.yaml") << "scenarios: [1, 9]\n" << systems;
    const auto result = test::runCommand(cli() + " bench " + (dir / "missing.yaml").string() +
                                         " --out " + (dir / "out").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("missing.yaml:3:"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("scenario9.yaml"), std::string::npos) << result.output;
  }
  {
    std::ofstream(dir / "compare.yaml") << "scenarios: [1]\n" << systems << "compare: [B, L]\n";
    const auto result = test::runCommand(cli() + " bench " + (dir / "compare.yaml").string() +
                                         " --out " + (dir / "out").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("compare.yaml:4:"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("no system named 'L'"), std::string::npos) << result.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "table1.csv"));
}

// `validate_with: fcl` re-checks every solved run's final trajectories densely in FCL (the
// runs plan in Bullet) and records the verdict in runs.jsonl; the summary counts them.
TEST(CliBench, ValidateWithReChecksEverySolvedRunInTheOtherPlugin) {
  const fs::path dir = test::scratchDir("cli-bench", "validate-with");
  const fs::path config = dir / "validated.yaml";
  // Scenario 1's B on 3 environments, re-checked in `plugin`.
  const auto writeConfig = [&](const std::string& plugin) {
    std::ofstream(config) << "scenarios: [1]\nenvironments: 3\nvalidate_with: " << plugin
                          << "\nsystems:\n  - {name: B, config: \""
                          << (test::sourceDir() / "examples/pick_place/scenario{N}.yaml").string()
                          << "\"}\n";
  };
  writeConfig("fcl");
  const auto result = test::runCommand(cli() + " bench " + config.string() + " --out " +
                                       (dir / "out").string() + " --quiet");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("re-checked in fcl: 3 of 3 solved runs collision-free"),
            std::string::npos)
      << result.output;
  const auto runs = test::splitLines(test::readTextFile(dir / "out" / "runs.jsonl"));
  ASSERT_EQ(runs.size(), 3u);
  for (const std::string& line : runs) {
    const nlohmann::json run = nlohmann::json::parse(line);
    ASSERT_TRUE(run["solved"].get<bool>()) << line;
    EXPECT_EQ(run["validated"], true) << line;
    EXPECT_EQ(run["validation"], "") << line;
  }
  // A plugin that is not there is an error at the key before any run.
  writeConfig("nosuch");
  const auto bad = test::runCommand(cli() + " bench " + config.string() + " --out " +
                                    (dir / "bad").string() + " --quiet");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("validated.yaml:3:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("validate_with: no collision_world plugin named 'nosuch'"),
            std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(dir / "bad" / "runs.jsonl"));
}

/// B and B+R on scenarios 1 and 4: B's scenario 1 runs are done in well under a second,
/// the rest takes over a minute on 2 cores (B+R fails scenario 4 slowly), so an early stop
/// always finds some runs finished and many not.
fs::path writeLongConfig(const fs::path& dir) {
  const fs::path examples = test::sourceDir() / "examples/pick_place";
  const fs::path config = dir / "long.yaml";
  std::ofstream(config) << "scenarios: [1, 4]\nenvironments: 50\nsystems:\n"
                        << "  - {name: B, config: \"" << (examples / "scenario{N}.yaml").string()
                        << "\"}\n"
                        << "  - {name: B+R, config: \""
                        << (examples / "scenario{N}_randomized.yaml").string() << "\"}\n";
  return config;
}

std::size_t finishedRuns(const std::vector<std::string>& runs) {
  std::size_t finished = 0;
  for (const std::string& line : runs) finished += line.find("\"not_run\"") == std::string::npos;
  return finished;
}

TEST(CliBench, TimeLimitReportsTheUnfinishedRunsAsNotRun) {
  const fs::path dir = test::scratchDir("cli-bench", "time-limit");
  const auto result =
      test::runCommand(cli() + " bench " + writeLongConfig(dir).string() +
                       " --jobs 2 --quiet --time-limit 3 --out " + (dir / "out").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("runs not run"), std::string::npos) << result.output;
  const auto runs = test::splitLines(test::readTextFile(dir / "out/runs.jsonl"));
  EXPECT_EQ(runs.size(), 200u);  // every run of the plan, finished or not
  EXPECT_GT(finishedRuns(runs), 0u);
  EXPECT_LT(finishedRuns(runs), 200u);
  const std::string md = test::readTextFile(dir / "out/table1.md");
  EXPECT_NE(md.find("Cut by --time-limit"), std::string::npos);
  EXPECT_NE(md.find("not run)"), std::string::npos) << md;
  EXPECT_EQ(test::splitLines(test::readTextFile(dir / "out/table1.csv")).size(), 5u);
}

TEST(CliBench, CtrlCKeepsTheFinishedRunsAndWritesTheTables) {
  const fs::path dir = test::scratchDir("cli-bench", "sigint");
  // The shell runs bench in the background, interrupts it after a while, and reports its
  // exit code. What finished by then is kept; the rest is "not_run".
  const auto result = test::runCommand(
      cli() + " bench " + writeLongConfig(dir).string() + " --jobs 2 --out " +
      (dir / "out").string() + " & pid=$!; sleep 3; kill -INT $pid; wait $pid; echo exit=$?");
  EXPECT_NE(result.output.find("exit=130"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("interrupted:"), std::string::npos) << result.output;
  EXPECT_NE(test::readTextFile(dir / "out/table1.md").find("Interrupted (Ctrl-C)"),
            std::string::npos);
  const auto runs = test::splitLines(test::readTextFile(dir / "out/runs.jsonl"));
  EXPECT_EQ(runs.size(), 200u);
  EXPECT_GT(finishedRuns(runs), 0u);
  EXPECT_LT(finishedRuns(runs), 200u);
}

}  // namespace
}  // namespace refinery
