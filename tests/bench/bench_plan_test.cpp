// The protocol's work: batches of batch_size, the same environment seeds for every system,
// distinct training seeds per batch, and no training problem on a test environment's seed.
#include <gtest/gtest.h>

#include <set>

#include "bench/bench_plan.h"
#include "refinery/learning/trainer.h"
#include "test_support.h"

namespace refinery::app {
namespace {

BenchConfig exampleConfig() {
  return BenchConfig::load(test::sourceDir() / "examples/bench/table1.yaml");
}

TEST(BenchPlan, TheExampleIsThePapersProtocol) {
  const BenchConfig config = exampleConfig();
  EXPECT_EQ(config.environments, 50);
  EXPECT_EQ(config.batch_size, 5);
  EXPECT_EQ(config.scenarios, (std::vector<BenchScenario>{1, 2, 3, 4, 5}));
  ASSERT_EQ(config.systems.size(), 4u);
  const BenchPlan plan = makeBenchPlan(config);
  EXPECT_EQ(plan.batches.size(), 4u * 5u * 10u);
  EXPECT_EQ(plan.runs(), 4u * 5u * 50u);
  for (const BenchBatch& batch : plan.batches) {
    EXPECT_EQ(batch.environments.size(), 5u);
    EXPECT_EQ(batch.environments.front(), 5 * batch.batch);
    EXPECT_EQ(batch.train, config.systems[batch.system].name == "L");
  }
}

TEST(BenchPlan, TrainingSeedsAreDistinctAndHeldOutFromTheEnvironments) {
  const BenchConfig config = exampleConfig();
  const BenchPlan plan = makeBenchPlan(config);
  std::set<std::uint64_t> training_seeds, training_problems, environments;
  for (const BenchBatch& batch : plan.batches) {
    for (int env : batch.environments) {
      environments.insert(benchEnvironmentSeed(config.seed, batch.scenario, env));
    }
    if (!batch.train) continue;
    EXPECT_TRUE(training_seeds.insert(batch.training_seed).second);
    const int problems =
        config.systemConfig(config.systems[batch.system], batch.scenario).training.problems;
    for (int j = 0; j < problems; ++j)
      training_problems.insert(Trainer::problemSeed(batch.training_seed, j));
  }
  EXPECT_EQ(training_seeds.size(), 50u);
  EXPECT_EQ(environments.size(), 5u * 50u);  // the same 250 for all four systems
  for (std::uint64_t seed : environments) EXPECT_EQ(training_problems.count(seed), 0u);
}

TEST(BenchPlan, QuickIsOneSmallBatchWithCappedTraining) {
  const BenchConfig config = exampleConfig().quickVersion();
  const BenchPlan plan = makeBenchPlan(config);
  EXPECT_EQ(plan.batches.size(), 4u * 5u);
  EXPECT_EQ(plan.runs(), 4u * 5u * 2u);
  const RunConfig l5 = config.systemConfig(config.systems[1], 5);
  EXPECT_EQ(l5.training.problems, 3);
  EXPECT_EQ(l5.training.samples_per_problem, 8);
  EXPECT_LE(l5.training.episode_length, 8);
}

TEST(BenchPlan, EnvironmentSeedsDependOnScenarioAndIndexOnly) {
  EXPECT_EQ(benchEnvironmentSeed(1, 3, 7), benchEnvironmentSeed(1, 3, 7));
  EXPECT_NE(benchEnvironmentSeed(1, 3, 7), benchEnvironmentSeed(1, 3, 8));
  EXPECT_NE(benchEnvironmentSeed(1, 3, 7), benchEnvironmentSeed(1, 4, 7));
  EXPECT_NE(benchEnvironmentSeed(1, 3, 7), benchEnvironmentSeed(2, 3, 7));
  EXPECT_NE(benchTrainingSeed(1, "L", 3, 0), benchTrainingSeed(1, "L", 3, 1));
}

}  // namespace
}  // namespace refinery::app
