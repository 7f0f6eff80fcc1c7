#pragma once
/// @file
/// Runs a BenchPlan on worker threads. Each worker has its own PluginLoader and makes a
/// fresh Pipeline per run (one plugin instance serves one thread, and no state
/// passes from one run to the next), so a run's result depends on its environment seed
/// only, not on --jobs or the order. A learning batch is trained first (from theta = 0;
/// its weights are written to a file) and its environments then run, possibly on other
/// workers, from that file.

#include <atomic>
#include <filesystem>
#include <functional>
#include <vector>

#include "bench/bench_config.h"
#include "bench/bench_plan.h"
#include "bench/bench_record.h"
#include "refinery/deadline.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {

struct BenchRunOptions {
  int jobs = 1;
  /// Bounds the whole bench: runs and trainings it cuts are recorded as not run.
  Deadline deadline = Deadline::never();
  /// Set (e.g. by a SIGINT handler) to schedule nothing more; running work finishes.
  const std::atomic<bool>* stop = nullptr;
  /// Folder for the trained weights files (created).
  std::filesystem::path weights_dir;
  /// Called on each worker's new PluginLoader before it creates anything (the Python
  /// module adds its in-process samplers there). Must be safe to call from any worker.
  std::function<void(PluginLoader&)> prepare_loader;
  /// Runs an earlier bench of the same plan finished (`--resume`): kept as they are and not
  /// run again. A run of the plan is matched by system, scenario and environment.
  std::vector<BenchRunRecord> finished;
  /// `--resume`: a learning batch whose weights file is already in weights_dir loads it
  /// instead of training again. Training is fixed by its seed, and the file is written
  /// atomically, so it is the file a new training would write.
  bool reuse_weights = false;
};

/// The weights file of one training batch in `weights_dir`: <system>_scenario3_batch0.yaml,
/// <system>_hanoi_3_batch0.yaml for a named scenario.
std::filesystem::path benchWeightsFile(const std::filesystem::path& weights_dir,
                                       const std::string& system, const BenchScenario& scenario,
                                       int batch);

/// Called on whichever worker finished, one at a time (serialized by the runner).
struct BenchCallbacks {
  std::function<void(const BenchRunRecord&)> on_run;
  std::function<void(const BenchTrainingRecord&)> on_training;
};

struct BenchOutcome {
  std::vector<BenchRunRecord> runs;  ///< every run of the plan, sorted; unfinished: "not_run"
  std::vector<BenchTrainingRecord> trainings;  ///< in plan order
  bool stopped = false;                        ///< `stop` was set before all work was done
  bool timed_out = false;                      ///< the deadline cut some work
  std::size_t finished() const;
};

/// Runs every batch of `plan`. Errors of a run (bad plugin settings, ...) propagate after
/// the workers have stopped.
BenchOutcome runBench(const BenchConfig& config, const BenchPlan& plan,
                      const BenchRunOptions& options, const BenchCallbacks& callbacks = {});

}  // namespace refinery::app
