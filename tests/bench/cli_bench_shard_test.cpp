// Past one machine ([G6]): `refinery bench --shard K/N` and `bench merge` give the folder of
// one unsharded run; an interrupted run finished with `--resume` equals an uninterrupted
// one; a merge refuses mixed, missing and unfinished shards; `--ompl-log` loads into OMPL's
// benchmark database; `bench compare` prints the change. Folders are compared with the
// clock's fields set aside (bench_folder.h).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench_folder.h"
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

test::CommandResult bench(const std::string& arguments) {
  return test::runCommand(cli() + " bench " + arguments + " --quiet");
}

/// B and U on scenario 1, three environments: a bench of a second or two.
fs::path writeTinyConfig(const fs::path& dir) {
  const fs::path examples = test::sourceDir() / "examples/pick_place";
  const fs::path config = dir / "tiny.yaml";
  std::ofstream(config) << "scenarios: [1]\nenvironments: 3\nsystems:\n"
                        << "  - {name: B, config: \"" << (examples / "scenario{N}.yaml").string()
                        << "\"}\n"
                        << "  - {name: U, config: \""
                        << (examples / "scenario{N}_uniform.yaml").string() << "\"}\n";
  return config;
}

void setJsonKey(const fs::path& file, const std::string& key, const nlohmann::json& value) {
  nlohmann::json json = nlohmann::json::parse(test::readTextFile(file));
  json[key] = value;
  std::ofstream(file) << json.dump(2);
}

TEST(CliBenchShards, FourQuickShardsMergeIntoTheUnshardedRun) {
  const fs::path dir = test::scratchDir("cli-bench-shards", "merge");
  const auto whole = bench(exampleConfig() + " --quick --jobs 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  std::string shards;
  std::size_t runs = 0;
  for (int k = 1; k <= 4; ++k) {
    const fs::path shard = dir / ("shard" + std::to_string(k));
    const auto result = bench(exampleConfig() + " --quick --jobs 2 --shard " + std::to_string(k) +
                              "/4 --out " + shard.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const auto shard_runs = test::splitLines(test::readTextFile(shard / "runs.jsonl"));
    EXPECT_FALSE(shard_runs.empty()) << "shard " << k << " has no runs";
    runs += shard_runs.size();
    // A training batch stays with its runs: the shard with L's scenario s runs has its weights.
    for (int s = 1; s <= 5; ++s) {
      const bool has_runs =
          test::readTextFile(shard / "runs.jsonl")
              .find("{\"system\":\"L\",\"scenario\":" + std::to_string(s)) != std::string::npos;
      EXPECT_EQ(has_runs,
                fs::exists(shard / "weights" / ("L_scenario" + std::to_string(s) + "_batch0.yaml")))
          << "shard " << k << ", scenario " << s;
    }
    shards += " " + shard.string();
  }
  EXPECT_EQ(runs, 40u);  // disjoint parts that cover the plan
  // In another order than 1..4, as a cluster's folders may come.
  const auto merged =
      test::runCommand(cli() + " bench merge " + (dir / "shard3").string() + " " +
                       (dir / "shard1").string() + " " + (dir / "shard4").string() + " " +
                       (dir / "shard2").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_SAME_BENCH_RESULTS(dir / "whole", dir / "merged");
  EXPECT_EQ(test::splitLines(test::readTextFile(dir / "merged/runs.jsonl")).size(), 40u);

  // What a merge refuses, each with exit 2 and a message that names it.
  const auto missing = test::runCommand(
      cli() + " bench merge " + (dir / "shard1").string() + " " + (dir / "shard2").string() + " " +
      (dir / "shard4").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("shards 3 of 4 are missing"), std::string::npos) << missing.output;

  const auto mixed =
      test::runCommand(cli() + " bench merge" + shards + " " + (dir / "whole").string() +
                       " --out " + (dir / "bad").string());
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("whole/bench.json: key 'shards'"), std::string::npos) << mixed.output;

  fs::copy(dir / "shard2", dir / "other-code", fs::copy_options::recursive);
  setJsonKey(dir / "other-code/bench.json", "code", "refinery 0.0.1 0000000");
  const auto code =
      test::runCommand(cli() + " bench merge " + (dir / "shard1").string() + " " +
                       (dir / "other-code").string() + " " + (dir / "shard3").string() + " " +
                       (dir / "shard4").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(code.exit_code, 2) << code.output;
  EXPECT_NE(code.output.find("other-code/bench.json: key 'code'"), std::string::npos)
      << code.output;

  const fs::path tiny = writeTinyConfig(dir);
  const auto other = bench(tiny.string() + " --shard 2/4 --out " + (dir / "tiny2").string());
  ASSERT_EQ(other.exit_code, 0) << other.output;
  const auto config =
      test::runCommand(cli() + " bench merge " + (dir / "shard1").string() + " " +
                       (dir / "tiny2").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(config.exit_code, 2) << config.output;
  EXPECT_NE(config.output.find("tiny2/bench.json: key 'fingerprint'"), std::string::npos)
      << config.output;

  // An unfinished shard: one of its runs did not run (as after Ctrl-C).
  fs::copy(dir / "shard2", dir / "unfinished", fs::copy_options::recursive);
  {
    std::string text = test::readTextFile(dir / "unfinished/runs.jsonl");
    const std::regex first_status("\"status\":\"[a-z_]+\"");
    text = std::regex_replace(text, first_status, "\"status\":\"not_run\"",
                              std::regex_constants::format_first_only);
    std::ofstream(dir / "unfinished/runs.jsonl") << text;
  }
  const auto unfinished =
      test::runCommand(cli() + " bench merge " + (dir / "shard1").string() + " " +
                       (dir / "unfinished").string() + " " + (dir / "shard3").string() + " " +
                       (dir / "shard4").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(unfinished.exit_code, 2) << unfinished.output;
  EXPECT_NE(unfinished.output.find("has 1 of"), std::string::npos) << unfinished.output;
  EXPECT_NE(unfinished.output.find("--shard 2/4 --resume"), std::string::npos) << unfinished.output;
  EXPECT_FALSE(fs::exists(dir / "bad/table1.csv"));
}

TEST(CliBenchShards, AnInterruptedQuickRunResumedEqualsTheUninterruptedRun) {
  const fs::path dir = test::scratchDir("cli-bench-shards", "resume");
  const auto whole = bench(exampleConfig() + " --quick --jobs 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  // Stopped as Ctrl-C stops it, after the 6th run, then killed while writing one more line.
  const fs::path resumed = dir / "resumed";
  const auto first =
      bench(exampleConfig() + " --quick --jobs 2 --stop-after 6 --out " + resumed.string());
  ASSERT_EQ(first.exit_code, 130) << first.output;
  std::vector<std::string> finished_lines;  // with their times: a run done again would differ
  for (const std::string& line : test::splitLines(test::readTextFile(resumed / "runs.jsonl"))) {
    if (line.find("\"not_run\"") == std::string::npos) finished_lines.push_back(line);
  }
  const std::size_t finished = finished_lines.size();
  EXPECT_GE(finished, 6u);
  EXPECT_LT(finished, 40u);
  std::ofstream(resumed / "runs.jsonl", std::ios::app) << "{\"system\":\"B\",\"scen";

  const auto second = bench(exampleConfig() + " --quick --jobs 2 --resume " + resumed.string());
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_NE(second.output.find("resuming: " + std::to_string(finished) + " runs kept"),
            std::string::npos)
      << second.output;
  EXPECT_SAME_BENCH_RESULTS(dir / "whole", resumed);
  // The finished runs were kept as they were, not run again.
  const std::string final_runs = test::readTextFile(resumed / "runs.jsonl");
  for (const std::string& line : finished_lines) {
    EXPECT_NE(final_runs.find(line + "\n"), std::string::npos) << "run again: " << line;
  }

  // A folder of another bench is not resumed with this one.
  const auto other = bench(writeTinyConfig(dir).string() + " --resume " + resumed.string());
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("bench.json: key 'fingerprint'"), std::string::npos) << other.output;
}

TEST(CliBenchShards, BadShardsAndAMissingConfigExitWithTwo) {
  const fs::path dir = test::scratchDir("cli-bench-shards", "bad");
  const fs::path tiny = writeTinyConfig(dir);
  for (const char* shard : {"5/4", "0/4", "2", "a/b", "1/0"}) {
    const auto result =
        bench(tiny.string() + " --shard " + shard + " --out " + (dir / "out").string());
    EXPECT_EQ(result.exit_code, 2) << shard << ": " << result.output;
    EXPECT_NE(result.output.find("--shard"), std::string::npos) << result.output;
  }
  const auto no_config = bench("--out " + (dir / "out").string());
  EXPECT_EQ(no_config.exit_code, 2) << no_config.output;
  EXPECT_NE(no_config.output.find("CONFIG is required"), std::string::npos) << no_config.output;
  const auto no_manifest =
      test::runCommand(cli() + " bench merge " + dir.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(no_manifest.exit_code, 2) << no_manifest.output;
  EXPECT_NE(no_manifest.output.find("bench.json: not found"), std::string::npos)
      << no_manifest.output;
  EXPECT_FALSE(fs::exists(dir / "out/table1.csv"));
}

/// OMPL's ompl_benchmark_statistics (Debian's ompl-demos), or "" when it is not installed.
std::string omplBenchmarkStatistics() {
  for (const char* path : {"/usr/bin/ompl_benchmark_statistics",
                           "/usr/share/ompl/demos/ompl_benchmark_statistics.py"}) {
    if (fs::exists(path)) return path;
  }
  const auto found =
      test::runCommand("dpkg -L ompl-demos 2>/dev/null | grep -m1 'ompl_benchmark_statistics'");
  const auto line = test::splitLines(found.output);
  return line.empty() ? "" : line.front();
}

TEST(CliBenchOmplLog, TheLogsLoadIntoOmplsDatabaseWithEveryRun) {
  const std::string statistics = omplBenchmarkStatistics();
  if (statistics.empty() || !fs::exists("/usr/bin/python3")) {
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian package ompl-demos) is not installed";
  }
  const fs::path dir = test::scratchDir("cli-bench-ompl", "log");
  const auto result = bench(writeTinyConfig(dir).string() + " --jobs 2 --out " +
                            (dir / "out").string() + " --ompl-log " + (dir / "ompl").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ASSERT_TRUE(fs::is_regular_file(dir / "ompl/scenario1.log"));
  const auto load = test::runCommand("cd " + dir.string() + " && /usr/bin/python3 " + statistics +
                                     " -d bench.db ompl/scenario1.log");
  ASSERT_EQ(load.exit_code, 0) << load.output;
  // Back out of the database: planner, environment, solved, MP calls, collision checks.
  const auto query = test::runCommand(
      "cd " + dir.string() +
      " && /usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('bench.db'); "
      "[print(*r) for r in c.execute('SELECT e.name, p.name, r.environment, r.solved, "
      "r.mp_calls, r.collision_checks FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id JOIN "
      "experiments e "
      "ON r.experimentid = e.id ORDER BY p.id, r.environment')]\"");
  ASSERT_EQ(query.exit_code, 0) << query.output;
  std::string expected;
  for (const std::string& line : test::splitLines(test::readTextFile(dir / "out/runs.jsonl"))) {
    const nlohmann::json run = nlohmann::json::parse(line);
    expected += "tiny_scenario1 " + run["system"].get<std::string>() + " " +
                std::to_string(run["env"].get<int>()) + " " +
                (run["solved"].get<bool>() ? "1" : "0") + " " +
                std::to_string(run["mp_calls"].get<int>()) + " " +
                std::to_string(run["collision_checks"].get<int>()) + "\n";
  }
  EXPECT_EQ(query.output, expected);
  EXPECT_EQ(test::splitLines(expected).size(), 6u);
}

TEST(CliBenchCompare, AFolderAgainstItselfChangesNothing) {
  const fs::path dir = test::scratchDir("cli-bench-compare", "self");
  const auto run = bench(writeTinyConfig(dir).string() + " --jobs 2 --out " + (dir / "a").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto result = test::runCommand(cli() + " bench compare " + (dir / "a").string() + " " +
                                       (dir / "a").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("| B | 1 | 100.00 | 100.00 |"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("| U | 1 |"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("| yes |"), std::string::npos) << result.output;
  const auto missing =
      test::runCommand(cli() + " bench compare " + (dir / "a").string() + " " + dir.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("bench.json: not found"), std::string::npos) << missing.output;
}

TEST(CliBenchSweep, OneCommandRunsEveryCombinationAsANamedSystem) {
  const fs::path dir = test::scratchDir("cli-bench-sweep", "grid");
  const fs::path examples = test::sourceDir() / "examples/pick_place";
  std::ofstream(dir / "sweep.yaml")
      << "scenarios: [1]\nenvironments: 2\nsystems:\n"
      << "  - {name: B, config: \"" << (examples / "scenario{N}.yaml").string() << "\"}\n"
      << "  - name: U\n    config: \"" << (examples / "scenario{N}_uniform.yaml").string()
      << "\"\n    grid: {refinement.max_iterations: [10, 100], refinement.max_replans: [1, 5]}\n";
  const auto result =
      bench((dir / "sweep.yaml").string() + " --jobs 2 --out " + (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto csv = test::splitLines(test::readTextFile(dir / "out/table1.csv"));
  ASSERT_EQ(csv.size(), 1u + 5u);
  EXPECT_EQ(csv[1].rfind("B,1,", 0), 0u);
  EXPECT_EQ(csv[2].rfind("U[max_iterations=10,max_replans=1],1,", 0), 0u) << csv[2];
  EXPECT_EQ(csv[5].rfind("U[max_iterations=100,max_replans=5],1,", 0), 0u) << csv[5];
  EXPECT_EQ(test::splitLines(test::readTextFile(dir / "out/runs.jsonl")).size(), 5u * 2u);
}

}  // namespace
}  // namespace refinery
