#pragma once
/// @file
/// Table I of Chitnis et al. 2016 from bench runs: per system and scenario, % solved, and the mean
/// motion-planning time and calls of the final refinement, averaged (as the paper does)
/// over the environments that every `compare` system (B and L) solves, plus the median
/// wall time per run and a 95% confidence interval on the MP calls.

#include <optional>
#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_record.h"

namespace refinery::app {

struct BenchTableRow {
  std::string system;
  BenchScenario scenario;
  int n_envs = 0;   ///< environments run (finished)
  int not_run = 0;  ///< environments of the plan not run (interrupted, time limit)
  int solved = 0;
  double solved_pct = 0.0;  ///< of n_envs
  /// Environments the averages are over: solved by this system and every compare system.
  int n_averaged = 0;
  std::optional<double> avg_mp_time_s;  ///< empty when n_averaged is 0
  std::optional<double> avg_mp_calls;
  /// Half width of the 95% confidence interval of avg_mp_calls (Student's t; needs 2+).
  std::optional<double> ci95_mp_calls;
  /// Over the same environments as avg_mp_calls: the straight pieces checked before a
  /// transit and the collision checks (pieces and MP calls), the work no MP call counts.
  std::optional<double> avg_straight_checks;
  std::optional<double> avg_collision_checks;
  std::optional<double> median_wall_s;  ///< over every finished run of the row
  /// Mean MP calls over all of this row's own successes (table1.md only): the only
  /// average left where a compare system solves nothing (our B in scenario 4).
  std::optional<double> own_mp_calls;
  /// Mean symbolic steps of the plan over the row's own successes (a failed run's last plan
  /// is no solution): how long the plans are, which the MP calls of a longer plan grow with.
  std::optional<double> avg_plan_length;
  /// Mean MP calls of all refinements of a run (the failed ones before replans too), over
  /// the same environments as avg_mp_calls, with its 95% CI; empty when a run of them has
  /// no total (a runs.jsonl from before it was recorded).
  std::optional<double> avg_total_mp_calls;
  std::optional<double> ci95_total_mp_calls;
};

/// Two-sided 95% quantile of Student's t with `df` degrees of freedom (0 for df <= 0).
double tQuantile95(int df);

/// The rows, in the config's system order, then by scenario (the paper's order is by
/// scenario; see benchTableMarkdown).
std::vector<BenchTableRow> benchTable(const BenchConfig& config,
                                      const std::vector<BenchRunRecord>& runs);

/// table1.csv: exactly `system,scenario,solved_pct,avg_mp_time_s,avg_mp_calls,median_wall_s,
/// n_envs,avg_straight_checks,avg_collision_checks,avg_plan_length,avg_total_mp_calls` (an
/// average with no
/// environment to average over is an empty field).
std::string benchTableCsv(const std::vector<BenchTableRow>& rows);

/// table1.md: the paper's layout (scenario by scenario, the systems in config order) and
/// the extra columns; `notes` are appended as lines below the table.
std::string benchTableMarkdown(const BenchConfig& config, const std::vector<BenchTableRow>& rows,
                               const std::vector<std::string>& notes);

}  // namespace refinery::app
