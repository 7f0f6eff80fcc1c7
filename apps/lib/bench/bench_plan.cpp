#include "bench/bench_plan.h"

#include <algorithm>
#include <set>
#include <string_view>

#include "refinery/error.h"
#include "refinery/learning/trainer.h"
#include "refinery/rng.h"

namespace refinery::app {

std::size_t BenchPlan::runs() const {
  std::size_t count = 0;
  for (const BenchBatch& batch : batches) count += batch.environments.size();
  return count;
}

namespace {

/// The scenario's stream: by its number, as before names existed, or by its name.
Rng forkScenario(const Rng& rng, const BenchScenario& scenario) {
  return scenario.named() ? rng.fork(std::string_view(scenario.text()))
                          : rng.fork(static_cast<std::uint64_t>(scenario.number()));
}

}  // namespace

std::uint64_t benchEnvironmentSeed(std::uint64_t bench_seed, const BenchScenario& scenario,
                                   int index) {
  return forkScenario(Rng(bench_seed).fork("bench environment"), scenario)
      .fork(static_cast<std::uint64_t>(index))
      .next();
}

std::uint64_t benchTrainingSeed(std::uint64_t bench_seed, const std::string& system,
                                const BenchScenario& scenario, int batch) {
  return forkScenario(Rng(bench_seed).fork("bench training").fork(system), scenario)
      .fork(static_cast<std::uint64_t>(batch))
      .next();
}

BenchPlan makeBenchPlan(const BenchConfig& config) {
  BenchPlan plan;
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    const BenchSystem& system = config.systems[s];
    for (const BenchScenario& scenario : config.scenarios) {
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
                          scenario.text() + ", batch " + std::to_string(b) +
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

}  // namespace refinery::app
