#include "bench/bench_plan.h"

#include <algorithm>
#include <set>

#include "refinery/error.h"
#include "refinery/learning/trainer.h"
#include "refinery/rng.h"

namespace refinery {

std::size_t BenchPlan::runs() const {
  std::size_t count = 0;
  for (const BenchBatch& batch : batches) count += batch.environments.size();
  return count;
}

std::uint64_t benchEnvironmentSeed(std::uint64_t bench_seed, int scenario, int index) {
  return Rng(bench_seed)
      .fork("bench environment")
      .fork(static_cast<std::uint64_t>(scenario))
      .fork(static_cast<std::uint64_t>(index))
      .next();
}

std::uint64_t benchTrainingSeed(std::uint64_t bench_seed, const std::string& system, int scenario,
                                int batch) {
  return Rng(bench_seed)
      .fork("bench training")
      .fork(system)
      .fork(static_cast<std::uint64_t>(scenario))
      .fork(static_cast<std::uint64_t>(batch))
      .next();
}

BenchPlan makeBenchPlan(const BenchConfig& config) {
  BenchPlan plan;
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    const BenchSystem& system = config.systems[s];
    for (int scenario : config.scenarios) {
      std::set<std::uint64_t> test_seeds;
      for (int i = 0; i < config.environments; ++i) {
        test_seeds.insert(benchEnvironmentSeed(config.seed, scenario, i));
      }
      const int problems =
          system.train ? config.systemConfig(system, scenario).training.problems : 0;
      for (int b = 0; b < config.batches(); ++b) {
        BenchBatch batch;
        batch.system = s;
        batch.scenario = scenario;
        batch.batch = b;
        batch.train = system.train;
        if (system.train) {
          batch.training_seed = benchTrainingSeed(config.seed, system.name, scenario, b);
          for (int j = 0; j < problems; ++j) {
            if (test_seeds.count(Trainer::problemSeed(batch.training_seed, j)) != 0) {
              throw Error("bench: a training problem of system " + system.name + ", scenario " +
                          std::to_string(scenario) + ", batch " + std::to_string(b) +
                          " has the seed of a test environment; change the bench seed");
            }
          }
        }
        const int end = std::min(config.environments, (b + 1) * config.batch_size);
        for (int i = b * config.batch_size; i < end; ++i) batch.environments.push_back(i);
        plan.batches.push_back(std::move(batch));
      }
    }
  }
  return plan;
}

}  // namespace refinery
