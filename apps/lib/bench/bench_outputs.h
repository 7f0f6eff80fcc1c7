#pragma once
/// @file
/// The result files of a bench folder, from its runs: runs.jsonl (sorted, "not_run" lines
/// included), table1.md, table1.csv and table1.svg, and with a `ladder:` ladder.csv and
/// ladder.svg, each written atomically. One function
/// for `refinery bench` and `refinery bench merge`, so that a merged folder is the
/// unsharded one.

#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_record.h"

namespace refinery::app {

struct BenchOutputText {
  std::string config;  ///< the bench config as given on the command line (the plot's title)
  bool quick = false;
  std::vector<std::string> notes;  ///< lines below the table in table1.md
};

/// Writes the files into `out` from `runs` (sorted by the caller).
void writeBenchOutputs(const std::filesystem::path& out, const BenchConfig& config,
                       const std::vector<BenchRunRecord>& runs, const BenchOutputText& text);

}  // namespace refinery::app
