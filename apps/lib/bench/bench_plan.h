#pragma once
/// @file
/// The protocol of Chitnis et al. 2016, Sec. VI-A as work: the test environments of each scenario
/// (the same for every system), grouped in batches; for a learning system each batch is
/// trained from theta = 0 with its own seed before its environments run. Every seed is
/// derived from the bench seed, so a run is fixed by its environment alone, whatever the
/// order or the thread it runs in.

#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_config.h"

namespace refinery::app {

/// One training batch, or (train false) a group of environments that need none.
struct BenchBatch {
  std::size_t system = 0;  ///< index into BenchConfig::systems
  BenchScenario scenario;
  int batch = 0;                    ///< 0-based within the scenario
  bool train = false;               ///< the system learns: train before the environments
  std::uint64_t training_seed = 0;  ///< Trainer::train's seed (when train)
  std::vector<int> environments;    ///< 0-based environment indices of the scenario
};

struct BenchPlan {
  std::vector<BenchBatch> batches;  ///< system by system, scenario by scenario, batch by batch
  std::size_t runs() const;         ///< environments over all batches
};

/// The seed of environment `index` of `scenario` (its problem and its run). A numbered
/// scenario's stream is forked by its number, a named one's by its name.
std::uint64_t benchEnvironmentSeed(std::uint64_t bench_seed, const BenchScenario& scenario,
                                   int index);
/// The training seed of batch `batch` of `scenario` for the system named `system`.
std::uint64_t benchTrainingSeed(std::uint64_t bench_seed, const std::string& system,
                                const BenchScenario& scenario, int batch);

/// The plan of `config`. Throws Error if an environment's seed equals the seed of one of
/// the training problems of its scenario (the test environments must be held out).
BenchPlan makeBenchPlan(const BenchConfig& config);

}  // namespace refinery::app
