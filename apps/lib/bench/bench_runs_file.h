#pragma once
/// @file
/// Reading DIR/runs.jsonl back: for `--resume` (the runs an interrupted bench finished)
/// and `refinery bench merge` (the runs of each shard).

#include <filesystem>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_record.h"

namespace refinery::app {

/// Every line of `file`, as records (system_index set from `config`). A last line
/// without its newline is the one a killed bench was writing: it is left out. Any
/// other bad line, or a system `config` does not name, throws Error naming file:line.
/// A later line for the same run replaces an earlier one.
std::vector<BenchRunRecord> readBenchRuns(const std::filesystem::path& file,
                                          const BenchConfig& config);

}  // namespace refinery::app
