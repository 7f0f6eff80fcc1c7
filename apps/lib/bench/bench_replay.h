#pragma once
/// @file
/// The browser replay of one run of a bench (`refinery bench CONFIG --out DIR --html FILE
/// --run SYSTEM/SCENARIO/ENV`, SCENARIO a number or a name): the run is made again — a bench run
/// depends on its config and its environment's seed only (bench_runner.h) — with the weights the
/// bench trained for its batch, read from DIR/weights/, when the system learns.

#include <filesystem>
#include <string>

#include "bench/bench_config.h"
#include "bench/bench_plan.h"

namespace refinery::app {

struct BenchRunChoice {
  std::string system;      ///< a system's name in the bench config, e.g. "B+R"
  BenchScenario scenario;  ///< a scenario (number or name) of the bench config
  int environment = 0;     ///< 0-based, as runs.jsonl's "env"
};

/// Reads "SYSTEM/SCENARIO/ENV" (e.g. "L/5/0", "L/hanoi_3/0") and checks it against `config`. Throws
/// ConfigError naming `--run` and listing the valid systems, scenarios or environments.
BenchRunChoice parseBenchRunChoice(const std::string& text, const BenchConfig& config);

/// Runs the chosen run again and returns its replay page (replay_page.h). For a learning
/// system the weights file of its batch must be in `weights_dir` (ConfigError otherwise).
std::string benchRunReplay(const BenchConfig& config, const BenchPlan& plan,
                           const BenchRunChoice& choice, const std::filesystem::path& weights_dir);

}  // namespace refinery::app
