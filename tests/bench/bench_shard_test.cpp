// --shard K/N: disjoint parts of whole batches that cover the plan, with the expensive
// trainings spread; a runs.jsonl line read back is the line; the change of `bench compare`
// and its Welch interval.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "bench/bench_compare.h"
#include "bench/bench_plan.h"
#include "bench/bench_runs_file.h"
#include "bench/bench_shard.h"
#include "refinery/error.h"
#include "test_support.h"

namespace refinery::app {
namespace {

BenchConfig exampleConfig() {
  return BenchConfig::load(test::sourceDir() / "examples/bench/table1.yaml");
}

TEST(BenchShard, KOfNIsParsedAndBadTextRefused) {
  const BenchShard shard = parseBenchShard("3/4");
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 4);
  for (const char* bad : {"0/4", "5/4", "4", "/4", "1/", "a/4", "1/4x", "-1/4", "1/0"}) {
    EXPECT_THROW(parseBenchShard(bad), Error) << bad;
  }
}

TEST(BenchShard, FourShardsOfTheExampleAreDisjointWholeBatchesCoveringThePlan) {
  const BenchConfig config = exampleConfig();
  const BenchPlan plan = makeBenchPlan(config);
  std::map<std::tuple<std::size_t, BenchScenario, int>, int> batch_owner;
  std::size_t runs = 0;
  for (int k = 1; k <= 4; ++k) {
    const BenchPlan part = benchShardPlan(config, plan, BenchShard{k, 4});
    EXPECT_GT(part.runs(), 0u);
    runs += part.runs();
    int scenario5_trainings = 0;
    for (const BenchBatch& batch : part.batches) {
      EXPECT_EQ(batch.environments.size(), 5u);  // whole batches
      EXPECT_TRUE(batch_owner.emplace(std::make_tuple(batch.system, batch.scenario, batch.batch), k)
                      .second);
      scenario5_trainings += batch.train && batch.scenario == 5;
    }
    // The ten scenario 5 trainings are most of the work: 2 or 3 per shard, not 10 in one.
    EXPECT_GE(scenario5_trainings, 2) << "shard " << k;
    EXPECT_LE(scenario5_trainings, 3) << "shard " << k;
  }
  EXPECT_EQ(batch_owner.size(), plan.batches.size());
  EXPECT_EQ(runs, plan.runs());
  // One shard is the plan.
  EXPECT_EQ(benchShardPlan(config, plan, BenchShard{1, 1}).batches.size(), plan.batches.size());
  // The split is fixed by the plan: every array task computes the same one.
  EXPECT_EQ(benchShardOfBatches(config, plan, 4), benchShardOfBatches(config, plan, 4));
}

TEST(BenchRunsFile, ALineReadBackIsTheLineAndACutLastLineIsLeftOut) {
  BenchRunRecord run;
  run.system = "L";
  run.scenario = 4;
  run.environment = 7;
  run.env_seed = 18446744073709551557ull;
  run.batch = 1;
  run.status = "solved";
  run.solved = true;
  run.mp_calls = 6;
  run.mp_time_s = 0.0123456789012345;
  run.wall_time_s = 1.5e-3;
  run.task_plans = 2;
  run.paths.push_back({"transit", "base", 1.23456, 1.2});
  const std::string line = run.jsonLine();
  EXPECT_EQ(BenchRunRecord::fromJson(line).jsonLine(), line);

  const BenchConfig config = exampleConfig();
  const auto dir = test::scratchDir("bench-runs-file", "read");
  std::ofstream(dir / "runs.jsonl") << line << "\n" << line.substr(0, 20);
  const auto runs = readBenchRuns(dir / "runs.jsonl", config);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].system_index, 1u);  // L is the example's second system

  std::ofstream(dir / "bad.jsonl") << line << "\n{\"system\": \"B\"}\n";
  try {
    readBenchRuns(dir / "bad.jsonl", config);
    FAIL() << "a line without its keys was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2: key 'scenario'"), std::string::npos)
        << e.what();
  }
}

BenchTableRow row(double mean, std::optional<double> ci, int n) {
  BenchTableRow r;
  r.system = "L";
  r.scenario = 4;
  r.solved_pct = 100.0;
  r.n_averaged = n;
  r.avg_mp_calls = mean;
  r.ci95_mp_calls = ci;
  return r;
}

TEST(BenchCompare, TheChangeIsSignificantWhenItsWelchIntervalExcludesZero) {
  // Equal spread and counts: se = ci / t(49) each, the change's df is 98, t = 1.980.
  const double t49 = tQuantile95(49);
  const auto small = compareBenchTables({row(6.0, 1.0, 50)}, {row(6.5, 1.0, 50)});
  ASSERT_EQ(small.size(), 1u);
  ASSERT_TRUE(small[0].mp_calls_ci95.has_value());
  EXPECT_NEAR(*small[0].mp_calls_change, 0.5, 1e-12);
  EXPECT_NEAR(*small[0].mp_calls_ci95, 1.980 * std::sqrt(2.0) / t49, 1e-9);
  EXPECT_FALSE(small[0].significant);
  const auto large = compareBenchTables({row(6.0, 1.0, 50)}, {row(9.0, 1.0, 50)});
  EXPECT_TRUE(large[0].significant);
  // No spread on either side: any change is real, none is not.
  EXPECT_TRUE(compareBenchTables({row(2.0, 0.0, 50)}, {row(2.1, 0.0, 50)})[0].significant);
  EXPECT_FALSE(compareBenchTables({row(2.0, 0.0, 50)}, {row(2.0, 0.0, 50)})[0].significant);
  // One environment has no interval: never called significant.
  const auto one = compareBenchTables({row(2.0, std::nullopt, 1)}, {row(9.0, 1.0, 50)});
  EXPECT_FALSE(one[0].mp_calls_ci95.has_value());
  EXPECT_FALSE(one[0].significant);
  // Rows only one side has are left out.
  BenchTableRow other = row(2.0, 0.0, 50);
  other.system = "B";
  EXPECT_TRUE(compareBenchTables({other}, {row(2.0, 0.0, 50)}).empty());
  EXPECT_NE(benchComparisonMarkdown(large, "a", "b").find("| +3.00 ± "), std::string::npos);
}

}  // namespace
}  // namespace refinery::app
