#include "bench/bench_shard.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "refinery/error.h"

namespace refinery::app {

namespace {

/// A run costs about as much as a few training samples; the exact figure only matters
/// for balance, never for results.
constexpr long kRunCost = 20;

}  // namespace

BenchShard parseBenchShard(const std::string& text) {
  const auto slash = text.find('/');
  BenchShard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing text");
    const std::string count = text.substr(slash + 1);
    shard.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("trailing text");
  } catch (const std::logic_error&) {
    throw Error("--shard: expected K/N such as 2/4, got '" + text + "'");
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw Error("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  }
  return shard;
}

std::vector<int> benchShardOfBatches(const BenchConfig& config, const BenchPlan& plan, int count) {
  std::map<std::pair<std::size_t, BenchScenario>, long> training_cost;  // a config loads once
  std::vector<long> cost(plan.batches.size());
  for (std::size_t b = 0; b < plan.batches.size(); ++b) {
    const BenchBatch& batch = plan.batches[b];
    cost[b] = kRunCost * static_cast<long>(batch.environments.size());
    if (!batch.train) continue;
    const auto key = std::make_pair(batch.system, batch.scenario);
    if (training_cost.count(key) == 0) {
      const auto training =
          config.systemConfig(config.systems[batch.system], batch.scenario).training;
      training_cost[key] = static_cast<long>(training.problems) * training.samples_per_problem;
    }
    cost[b] += training_cost[key];
  }
  std::vector<std::size_t> order(plan.batches.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&cost](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<long> load(static_cast<std::size_t>(count), 0);
  std::vector<int> shard_of(plan.batches.size(), 0);
  for (std::size_t b : order) {
    const auto least = std::min_element(load.begin(), load.end());  // the first on ties
    shard_of[b] = static_cast<int>(least - load.begin());
    *least += cost[b];
  }
  return shard_of;
}

BenchPlan benchShardPlan(const BenchConfig& config, const BenchPlan& plan, BenchShard shard) {
  if (shard.count == 1) return plan;
  const std::vector<int> shard_of = benchShardOfBatches(config, plan, shard.count);
  BenchPlan part;
  for (std::size_t b = 0; b < plan.batches.size(); ++b) {
    if (shard_of[b] == shard.index - 1) part.batches.push_back(plan.batches[b]);
  }
  return part;
}

}  // namespace refinery::app
