// Named scenarios, per-system overrides and the ladder, on the config and on hand-made
// records: a name is what "{N}" becomes and a string in runs.jsonl, a number keeps the seeds
// it always had, one run config serves B and an overridden U, and a ladder scenario the bench
// does not run is an error at the key.
#include <gtest/gtest.h>

#include <fstream>

#include "bench/bench_config.h"
#include "bench/bench_ladder.h"
#include "bench/bench_ladder_plot.h"
#include "bench/bench_plan.h"
#include "bench/bench_record.h"
#include "bench/bench_runner.h"
#include "bench/bench_table.h"
#include "refinery/error.h"
#include "refinery/rng.h"
#include "test_support.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

/// Scenarios named after examples/pick_place's files, so "{N}.yaml" finds them; B runs the
/// config as it is, U with uniform samplers through overrides. `ladder` is appended.
fs::path writeNamed(const fs::path& dir, const std::string& ladder) {
  const fs::path file = dir / "named.yaml";
  std::ofstream(file) << "scenarios: [scenario1, scenario2]\nenvironments: 2\nsystems:\n"
                      << "  - {name: B, config: \""
                      << (test::sourceDir() / "examples/pick_place/{N}.yaml").string() << "\"}\n"
                      << "  - name: U\n    config: \""
                      << (test::sourceDir() / "examples/pick_place/{N}.yaml").string() << "\"\n"
                      << "    overrides: {plugins.samplers.grasp_pose.plugin: uniform,\n"
                      << "                plugins.samplers.base_pose: {plugin: uniform}}\n"
                      << ladder;
  return file;
}

TEST(BenchNamed, NamesAreScenariosAndOverridesChangeOnlyTheirKeys) {
  const fs::path dir = test::scratchDir("bench-named", "config");
  const BenchConfig config = BenchConfig::load(writeNamed(
      dir, "ladder: {scenarios: [scenario2, scenario1], x: [2, 1], label: obstructions}\n"));
  ASSERT_EQ(config.scenarios.size(), 2u);
  EXPECT_TRUE(config.scenarios[0].named());
  EXPECT_EQ(config.scenarios[0].text(), "scenario1");
  EXPECT_EQ(config.systemConfigPath(config.systems[1], config.scenarios[1]).filename(),
            "scenario2.yaml");
  const RunConfig b = config.systemConfig(config.systems[0], config.scenarios[0]);
  const RunConfig u = config.systemConfig(config.systems[1], config.scenarios[0]);
  EXPECT_EQ(b.samplers.at("grasp_pose").plugin, "baseline");
  EXPECT_EQ(u.samplers.at("grasp_pose").plugin, "uniform");
  EXPECT_EQ(u.samplers.at("base_pose").plugin, "uniform");
  EXPECT_EQ(u.samplers.at("putdown_pose").plugin, "baseline");  // not overridden
  EXPECT_EQ(config.systems[1].name, "U");                       // no grid: no renaming
  EXPECT_EQ(config.ladder.scenarios, (std::vector<BenchScenario>{"scenario2", "scenario1"}));
  EXPECT_EQ(config.ladder.x, (std::vector<double>{2, 1}));
  EXPECT_EQ(config.ladder.label, "obstructions");
  // A name's seeds are its own, distinct per scenario and per environment.
  EXPECT_NE(benchEnvironmentSeed(1, "scenario1", 0), benchEnvironmentSeed(1, "scenario2", 0));
  EXPECT_NE(benchEnvironmentSeed(1, "scenario1", 0), benchEnvironmentSeed(1, "scenario1", 1));
  EXPECT_EQ(benchWeightsFile("w", "L", "hanoi_3", 2), fs::path("w/L_hanoi_3_batch2.yaml"));
  EXPECT_EQ(benchWeightsFile("w", "L", 3, 2), fs::path("w/L_scenario3_batch2.yaml"));
}

TEST(BenchNamed, ANumberKeepsTheSeedsItHadBeforeNames) {
  // The derivation docs/bench.md gives, written out: Table I's runs must not move.
  const std::uint64_t seed =
      Rng(1).fork("bench environment").fork(std::uint64_t{3}).fork(std::uint64_t{7}).next();
  EXPECT_EQ(benchEnvironmentSeed(1, 3, 7), seed);
  EXPECT_EQ(benchTrainingSeed(1, "L", 3, 1), Rng(1)
                                                 .fork("bench training")
                                                 .fork(std::string_view("L"))
                                                 .fork(std::uint64_t{3})
                                                 .fork(std::uint64_t{1})
                                                 .next());
}

TEST(BenchNamed, ARunRecordKeepsANameAsAStringAndANumberAsANumber) {
  BenchRunRecord run;
  run.system = "B";
  run.scenario = "clutter_ladder_04";
  run.status = "solved";
  run.solved = true;
  run.plan_length = 16;
  const std::string line = run.jsonLine();
  EXPECT_EQ(line.rfind("{\"system\":\"B\",\"scenario\":\"clutter_ladder_04\",", 0), 0u) << line;
  const BenchRunRecord back = BenchRunRecord::fromJson(line);
  EXPECT_EQ(back.scenario, BenchScenario("clutter_ladder_04"));
  EXPECT_EQ(back.plan_length, std::optional<std::size_t>(16));
  EXPECT_EQ(back.jsonLine(), line);
  run.scenario = 4;
  EXPECT_EQ(run.jsonLine().rfind("{\"system\":\"B\",\"scenario\":4,", 0), 0u) << run.jsonLine();
  // A line written before plan_length existed still reads; its run has no plan length.
  std::string old = run.jsonLine();
  old = old.substr(0, old.find(",\"plan_length\"")) + "}";
  EXPECT_FALSE(BenchRunRecord::fromJson(old).plan_length.has_value());
  // Numbers sort before names, names alphabetically.
  EXPECT_LT(BenchScenario(5), BenchScenario("a"));
  EXPECT_LT(BenchScenario("clutter_ladder_02"), BenchScenario("clutter_ladder_10"));
}

TEST(BenchNamed, BadNamesAndLaddersAreLocatedErrors) {
  const fs::path dir = test::scratchDir("bench-named", "bad");
  auto expectError = [&](const std::string& ladder, const std::string& where,
                         const std::string& what) {
    try {
      BenchConfig::load(writeNamed(dir, ladder));
      ADD_FAILURE() << "accepted: " << ladder;
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(where), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  };
  expectError("ladder: {scenarios: [scenario1, scenario3], x: [1, 3]}\n", "named.yaml:9:33:",
              "ladder.scenarios: 'scenario3' is not one of the bench's scenarios");
  expectError("ladder: {scenarios: [scenario1, scenario2], x: [1]}\n",
              "named.yaml:9:", "ladder.x: has 1 values for 2 scenarios");
  expectError("ladder: {scenarios: [scenario1], x: [1], lable: n}\n", "named.yaml:9:", "lable");
  expectError("ladder: {scenarios: [scenario1, scenario1], x: [1, 1]}\n",
              "named.yaml:9:", "listed twice");
  const fs::path bad_name = dir / "bad_name.yaml";
  std::ofstream(bad_name) << "scenarios: [1, 2x]\nsystems:\n  - {name: B, config: b.yaml}\n";
  EXPECT_THROW(
      {
        try {
          BenchConfig::load(bad_name);
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("bad_name.yaml:1:16: scenarios:"), std::string::npos)
              << e.what();
          throw;
        }
      },
      ConfigError);
}

TEST(BenchNamed, AnOverrideTheRunConfigRejectsIsAnErrorAtOverrides) {
  const fs::path dir = test::scratchDir("bench-named", "override");
  const fs::path file = dir / "override.yaml";
  std::ofstream(file) << "scenarios: [1]\nsystems:\n  - name: U\n    config: \""
                      << (test::sourceDir() / "examples/pick_place/scenario{N}.yaml").string()
                      << "\"\n    overrides: {refinement.max_iteration: 5}\n";
  try {
    BenchConfig::load(file);
    FAIL() << "an unknown override key was accepted";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("override.yaml:5:16: systems[0].overrides: system U:"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("max_iteration"), std::string::npos) << message;
  }
}

TEST(BenchLadder, OneRowPerSystemAndLadderScenarioWithItsXAndALinePerSystem) {
  BenchConfig config;
  config.scenarios = {"a", "b", "c"};
  config.systems = {BenchSystem{"B", "b.yaml", false, {}}, BenchSystem{"U", "u.yaml", false, {}}};
  config.ladder.scenarios = {"c", "a"};
  config.ladder.x = {14, 1};
  config.ladder.label = "objects";
  std::vector<BenchTableRow> rows;
  for (const char* system : {"B", "U"}) {
    for (const char* scenario : {"a", "b", "c"}) {
      BenchTableRow row;
      row.system = system;
      row.scenario = scenario;
      row.n_envs = 2;
      row.solved_pct = 50.0;
      if (std::string(system) == "B" || std::string(scenario) == "a") row.median_wall_s = 0.25;
      rows.push_back(row);
    }
  }
  const auto ladder = benchLadder(config, rows);
  EXPECT_EQ(benchLadderCsv(ladder),
            "system,scenario,x,solved_pct,median_wall_s\n"
            "B,c,14,50.00,0.2500\n"
            "B,a,1,50.00,0.2500\n"
            "U,c,14,50.00,\n"
            "U,a,1,50.00,0.2500\n");
  const std::string svg = benchLadderSvg(config, ladder, "t");
  std::size_t lines = 0;
  for (auto at = svg.find("class=\"line\""); at != std::string::npos;
       at = svg.find("class=\"line\"", at + 1))
    ++lines;
  EXPECT_EQ(lines, 2u);
  EXPECT_NE(svg.find(">objects</text>"), std::string::npos);
  EXPECT_NE(svg.find("median wall time per run (s, log scale)"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend\" x=\"159.0\" y=\"462\" font-size=\"13\">U</text>"),
            std::string::npos)
      << svg;
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

}  // namespace
}  // namespace refinery::app
