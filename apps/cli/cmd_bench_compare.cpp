// `refinery bench compare A B`: per system and scenario of two bench result folders, the
// change in % solved and in the mean MP calls, with a 95% interval of the change, so that a
// change of code or settings can be judged (bench/bench_compare.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "bench/bench_compare.h"
#include "bench/bench_config.h"
#include "bench/bench_manifest.h"
#include "bench/bench_runs_file.h"
#include "bench/bench_table.h"
#include "bench_subcommands.h"
#include "refinery/error.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string a;
  std::string b;
};

/// Table I of a result folder, from its runs and the config its bench.json names.
std::vector<BenchTableRow> folderTable(const fs::path& dir) {
  const BenchManifest manifest = BenchManifest::read(dir / "bench.json");
  BenchConfig config = BenchConfig::load(manifest.config_file);
  if (manifest.quick) config = config.quickVersion();
  return benchTable(config, readBenchRuns(dir / "runs.jsonl", config));
}

int runCompare(const CompareOptions& options) {
  const auto rows = compareBenchTables(folderTable(options.a), folderTable(options.b));
  if (rows.empty()) {
    throw Error("bench compare: " + options.a + " and " + options.b +
                " have no system and scenario in common");
  }
  std::cout << benchComparisonMarkdown(rows, options.a, options.b);
  return kExitOk;
}

}  // namespace

Command addBenchCompareCommand(CLI::App& bench) {
  auto options = std::make_shared<CompareOptions>();
  auto* app = bench.add_subcommand(
      "compare", "Per system and scenario, the change from result folder A to B, with its 95% CI");
  app->add_option("a", options->a, "The first result folder (the baseline)")->required();
  app->add_option("b", options->b, "The second result folder")->required();
  return Command{app, [options] { return runCompare(*options); }};
}

}  // namespace refinery::app
