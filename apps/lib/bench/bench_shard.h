#pragma once
/// @file
/// `--shard K/N`: the K-th of N disjoint parts of a bench plan, for N machines or N Slurm
/// array tasks. A part is a set of whole batches, so a training batch and its
/// environments stay together (the runs load the weights that batch trained). The parts
/// depend on the plan alone, so every task computes the same split.

#include <string>

#include "bench/bench_config.h"
#include "bench/bench_plan.h"

namespace refinery::app {

struct BenchShard {
  int index = 1;  ///< 1-based, as Slurm's --array=1-N gives it
  int count = 1;
};

/// "K/N" with 1 <= K <= N. Throws Error quoting `text` otherwise.
BenchShard parseBenchShard(const std::string& text);

/// Which shard (0-based) each batch of `plan` goes to. The batches are dealt
/// longest-first to the least loaded shard, with a batch's cost estimated as its
/// training's N x L plus a fixed cost per run, so that the scenario 5 trainings spread
/// over the shards instead of piling up in one.
std::vector<int> benchShardOfBatches(const BenchConfig& config, const BenchPlan& plan, int count);

/// The batches of `plan` that `shard` runs, in plan order.
BenchPlan benchShardPlan(const BenchConfig& config, const BenchPlan& plan, BenchShard shard);

}  // namespace refinery::app
