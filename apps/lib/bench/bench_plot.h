#pragma once
/// @file
/// table1.svg: the systems compared per scenario, as grouped bars: % solved (left panel)
/// and the mean MP calls of the final refinement with their 95% confidence interval (right).

#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_table.h"

namespace refinery::app {

/// A standalone SVG document. `title` goes on top (e.g. the bench config and the date).
std::string benchPlotSvg(const BenchConfig& config, const std::vector<BenchTableRow>& rows,
                         const std::string& title);

}  // namespace refinery::app
