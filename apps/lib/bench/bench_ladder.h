#pragma once
/// @file
/// A bench's ladder: scenarios of increasing difficulty, each at a number x (the clutter
/// ladder's objects: 1, 2, 4, ..., 14), so that how a system's time grows with x can be read
/// off. The bench then also writes ladder.csv (system, scenario, x, solved_pct,
/// median_wall_s) and ladder.svg (the median wall time against x, one line per system).
///
///   ladder: {scenarios: [clutter_ladder_01, clutter_ladder_02], x: [1, 2], label: objects}

#include <optional>
#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_table.h"
#include "refinery/config.h"

namespace refinery::app {

/// Reads the `ladder:` mapping. A scenario that is not one of `scenarios` (or is listed
/// twice), an x count other than the scenarios', or an unknown key is a ConfigError naming
/// file:line:column and the key.
BenchLadder readBenchLadder(ConfigReader& ladder, const std::vector<BenchScenario>& scenarios);

struct BenchLadderRow {
  std::string system;
  BenchScenario scenario;
  double x = 0.0;
  double solved_pct = 0.0;
  std::optional<double> median_wall_s;  ///< over every finished run; empty when none ran
};

/// Per system (config order), the ladder's scenarios in the ladder's order, from the table.
std::vector<BenchLadderRow> benchLadder(const BenchConfig& config,
                                        const std::vector<BenchTableRow>& rows);

/// ladder.csv: exactly `system,scenario,x,solved_pct,median_wall_s` (no run: empty field).
std::string benchLadderCsv(const std::vector<BenchLadderRow>& rows);

}  // namespace refinery::app
