#pragma once
/// @file
/// `refinery bench compare A B`: per system and scenario that both result folders have,
/// the change in % solved and in the mean MP calls of the final refinement, with a 95%
/// confidence interval of the change (Welch's t, from each row's mean, its confidence
/// interval and its count), so that a change of code or settings can be judged.

#include <optional>
#include <string>
#include <vector>

#include "bench/bench_table.h"

namespace refinery::app {

struct BenchComparisonRow {
  std::string system;
  BenchScenario scenario;
  BenchTableRow a;
  BenchTableRow b;
  std::optional<double> mp_calls_change;  ///< b - a; empty when a row has no average
  /// Half width of the change's 95% interval (Welch); empty when a row averages fewer
  /// than 2 environments.
  std::optional<double> mp_calls_ci95;
  /// The interval excludes 0. A change with no interval is never called significant.
  bool significant = false;
};

/// The rows of `a` that `b` also has (same system name and scenario), in a's order.
std::vector<BenchComparisonRow> compareBenchTables(const std::vector<BenchTableRow>& a,
                                                   const std::vector<BenchTableRow>& b);

/// A markdown table of the comparison, with a line saying how to read it.
std::string benchComparisonMarkdown(const std::vector<BenchComparisonRow>& rows,
                                    const std::string& a_name, const std::string& b_name);

}  // namespace refinery::app
