#pragma once
/// @file
/// `--ompl-log DIR`: the bench in OMPL's benchmark log format
/// (https://ompl.kavrakilab.org/benchmark.html, "Log file format"), one file per scenario
/// (the experiment), each system a "planner" and each test environment one of its runs.
/// OMPL's `ompl_benchmark_statistics` reads them into the SQLite database that Planner
/// Arena plots.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_record.h"

namespace refinery::app {

/// What the log says about where it was made (OMPL's experiment header).
struct BenchOmplLogInfo {
  std::string config;  ///< the bench config as given
  std::string hostname;
  std::string date;
  double total_time_s = 0.0;  ///< the whole bench's wall time
};

/// The log of `scenario`: per system the finished runs in environment order, with the
/// properties time (the run's wall time), solved, mp_calls, mp_time (final refinement),
/// task_plans and environment.
std::string benchOmplLog(const BenchConfig& config, const BenchScenario& scenario,
                         const std::vector<BenchRunRecord>& runs, const BenchOmplLogInfo& info);

/// Writes DIR/scenario<N>.log (DIR/<name>.log for a named one) for every scenario of
/// `config` (atomically).
void writeBenchOmplLogs(const std::filesystem::path& dir, const BenchConfig& config,
                        const std::vector<BenchRunRecord>& runs, const BenchOmplLogInfo& info);

}  // namespace refinery::app
