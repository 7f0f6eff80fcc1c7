#pragma once
/// @file
/// ladder.svg: the median wall time per run against the ladder's x (log y axis), one line
/// per system, with axis labels and a legend (bench_ladder.h).

#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_ladder.h"

namespace refinery::app {

/// A standalone SVG document; `title` goes on top.
std::string benchLadderSvg(const BenchConfig& config, const std::vector<BenchLadderRow>& rows,
                           const std::string& title);

}  // namespace refinery::app
