// Named scenarios, per-system overrides and the ladder end to end: a bench over two named
// scenarios (copies of examples/pick_place/scenario1.yaml, a generator, and of
// blocked_can.yaml, a scene file whose environments differ by their run seed only), with B
// and an overridden U, writes named rows with the new column and the ladder's files; shards
// merge, bench compare and --run handle the names; a bad ladder key is exit 2 at file:line.
#include <gtest/gtest.h>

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

test::CommandResult bench(const std::string& arguments) {
  return test::runCommand(test::cliPath().string() + " bench " + arguments + " --quiet");
}

/// `example` (a file of examples/pick_place/) copied to `to`, its paths made absolute and
/// its samplers the hand-coded ones.
void copyExample(const std::string& example, const fs::path& to) {
  const fs::path examples = test::sourceDir() / "examples";
  std::string text = test::readTextFile(examples / "pick_place" / example);
  text =
      std::regex_replace(text, std::regex("\\.\\./models/"), (examples / "models").string() + "/");
  text =
      std::regex_replace(text, std::regex("\\.\\./scenes/"), (examples / "scenes").string() + "/");
  text = std::regex_replace(text, std::regex("\\{plugin: uniform\\}"), "{plugin: baseline}");
  std::ofstream(to) << text;
}

/// The bench: scenarios one_obstruction and blocked_can, 2 environments, B as is and U with
/// uniform samplers by overrides, and a ladder over both. `ladder` replaces the ladder.
fs::path writeNamedBench(const fs::path& dir, const std::string& ladder = "") {
  copyExample("scenario1.yaml", dir / "one_obstruction.yaml");
  copyExample("blocked_can.yaml", dir / "blocked_can.yaml");
  const fs::path config = dir / "named.yaml";
  std::ofstream(config)
      << "scenarios: [one_obstruction, blocked_can]\nenvironments: 2\nbatch_size: 2\n"
      << "systems:\n"
      << "  - {name: B, config: \"{N}.yaml\"}\n"
      << "  - name: U\n    config: \"{N}.yaml\"\n"
      << "    overrides: {plugins.samplers.grasp_pose: {plugin: uniform}, "
         "plugins.samplers.putdown_pose: {plugin: uniform}, "
         "plugins.samplers.base_pose: {plugin: uniform}}\n"
      << (ladder.empty()
              ? "ladder: {scenarios: [one_obstruction, blocked_can], x: [1, 2], label: objects}\n"
              : ladder);
  return config;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

TEST(CliBenchNamed, NamedRowsTheNewColumnAndTheLadder) {
  const fs::path dir = test::scratchDir("cli-bench-named", "run");
  const fs::path config = writeNamedBench(dir);
  const fs::path out = dir / "out";
  const auto result = bench(config.string() + " --jobs 2 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ladder.csv, ladder.svg"), std::string::npos) << result.output;

  const auto csv = test::splitLines(test::readTextFile(out / "table1.csv"));
  ASSERT_EQ(csv.size(), 1u + 2u * 2u);
  EXPECT_EQ(csv[0],
            "system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,n_envs,"
            "avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls");
  const std::vector<std::string> keys = {"B,one_obstruction", "B,blocked_can", "U,one_obstruction",
                                         "U,blocked_can"};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto row = fields(csv[i + 1]);
    ASSERT_EQ(row.size(), 11u) << csv[i + 1];
    EXPECT_EQ(row[0] + "," + row[1], keys[i]);
    EXPECT_EQ(row[6], "2");  // both environments ran
    // A solved pick and place is a grasp and a putdown at the least; blocked_can grasps
    // and puts down the obstruction first.
    if (row[2] != "0.00") {
      EXPECT_GE(std::stod(row[9]), row[1] == "blocked_can" ? 4.0 : 2.0) << csv[i + 1];
    }
  }
  EXPECT_NE(test::readTextFile(out / "table1.md").find("| U | blocked_can |"), std::string::npos);

  const auto runs = test::splitLines(test::readTextFile(out / "runs.jsonl"));
  ASSERT_EQ(runs.size(), 8u);
  const nlohmann::json first = nlohmann::json::parse(runs[0]);
  EXPECT_EQ(first["scenario"], "blocked_can");  // names sort alphabetically
  // blocked_can is a scene: its two environments are two run seeds of the same problem.
  EXPECT_NE(first["env_seed"], nlohmann::json::parse(runs[1])["env_seed"]);

  const auto ladder = test::splitLines(test::readTextFile(out / "ladder.csv"));
  ASSERT_EQ(ladder.size(), 5u);
  EXPECT_EQ(ladder[0], "system,scenario,x,solved_pct,median_wall_s");
  const std::vector<std::string> ladder_keys = {"B,one_obstruction,1", "B,blocked_can,2",
                                                "U,one_obstruction,1", "U,blocked_can,2"};
  for (std::size_t i = 0; i < ladder_keys.size(); ++i) {
    const auto row = fields(ladder[i + 1]);
    ASSERT_EQ(row.size(), 5u) << ladder[i + 1];
    EXPECT_EQ(row[0] + "," + row[1] + "," + row[2], ladder_keys[i]);
    EXPECT_FALSE(row[4].empty()) << ladder[i + 1];  // every row ran, so it has a median
  }
  const std::string svg = test::readTextFile(out / "ladder.svg");
  EXPECT_NE(svg.find(">objects</text>"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend\""), std::string::npos);
  EXPECT_NE(svg.find(">U</text>"), std::string::npos);

  // bench compare and the replay of one run take the names.
  const auto compare = test::runCommand(test::cliPath().string() + " bench compare " +
                                        out.string() + " " + out.string());
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  EXPECT_NE(compare.output.find("| U | blocked_can |"), std::string::npos) << compare.output;
  const fs::path html = dir / "replay.html";
  const auto replay = bench(config.string() + " --out " + out.string() + " --html " +
                            html.string() + " --run B/one_obstruction/1");
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_TRUE(fs::is_regular_file(html));
  const auto unknown = bench(config.string() + " --out " + out.string() + " --html " +
                             html.string() + " --run B/two_obstructions/1");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no scenario two_obstructions"), std::string::npos);

  // Two shards merged are the unsharded folder, ladder included.
  std::string shards;
  for (int k = 1; k <= 2; ++k) {
    const fs::path shard = dir / ("shard" + std::to_string(k));
    const auto part = bench(config.string() + " --jobs 2 --shard " + std::to_string(k) +
                            "/2 --out " + shard.string());
    ASSERT_EQ(part.exit_code, 0) << part.output;
    shards += " " + shard.string();
  }
  const auto merge = test::runCommand(test::cliPath().string() + " bench merge" + shards +
                                      " --out " + (dir / "merged").string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_SAME_BENCH_RESULTS(out, dir / "merged");
  const auto clockless = [](const fs::path& file) {  // median_wall_s set aside
    return std::regex_replace(test::readTextFile(file), std::regex(",[0-9.]*\n"), ",T\n");
  };
  EXPECT_EQ(clockless(out / "ladder.csv"), clockless(dir / "merged/ladder.csv"));
}

TEST(CliBenchNamed, ABadLadderKeyIsExitTwoAtFileAndLine) {
  const fs::path dir = test::scratchDir("cli-bench-named", "bad");
  const fs::path config = writeNamedBench(
      dir, "ladder:\n  scenarios: [one_obstruction, clutter_ladder_05]\n  x: [1, 5]\n");
  const auto result = bench(config.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("named.yaml:10:32: ladder.scenarios: 'clutter_ladder_05' is not "
                               "one of the bench's scenarios"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "table1.csv"));
}

}  // namespace
}  // namespace refinery
