#pragma once
/// @file
/// The config of `refinery bench` (Chitnis et al. 2016, Sec. VI-A and Table I): which systems run
/// on which scenarios, how many test environments, in batches of how many, and the smaller numbers
/// of --quick. Read strictly: an unknown or malformed key is a ConfigError naming file:line and the
/// key.
///
///   seed: 1                      # environment and training seeds derive from it
///   scenarios: [1, 2, 3, 4, 5]   # or names: [hanoi_3, clutter_ladder_04]
///   environments: 50             # test environments per scenario
///   batch_size: 5                # a learning system trains once per batch, from theta = 0
///   compare: [B, L]              # averages over environments all of these solve
///   systems:
///     - {name: B, config: "../pick_place/scenario{N}.yaml"}
///     - {name: L, config: "../pick_place/scenario{N}_learned.yaml", train: true}
///   quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
///
/// A sweep: a system with `grid:` (keys of its run config, dotted, each with a list of
/// values) stands for one system per combination, named after it, e.g.
///     - name: L
///       config: "../pick_place/scenario{N}_learned.yaml"
///       train: true
///       grid: {training.step_size: [0.01, 0.05], refinement.max_iterations: [50, 100]}
/// gives L[step_size=0.01,max_iterations=50], L[step_size=0.01,max_iterations=100], ...
///
/// A system with `overrides:` (the same dotted keys, each with one value) runs its config
/// with those values, under its own name, so that one run config serves several systems:
///     - {name: U, config: "../tamp/{N}.yaml", overrides: {plugins.samplers.grasp_pose: {plugin:
///     uniform}}}
///
/// A ladder (bench_ladder.h): some of the scenarios, each at a value x (e.g. the number of
/// objects), drawn as the median wall time against x:
///   ladder: {scenarios: [clutter_ladder_01, clutter_ladder_02], x: [1, 2], label: objects}

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_scenario.h"
#include "refinery/run_config.h"

namespace refinery::app {

/// One system of the comparison (a row group of Table I).
struct BenchSystem {
  std::string name;    ///< e.g. "B", "L", "B+R"
  std::string config;  ///< the run config, "{N}" standing for the scenario (number or name)
  /// Trains the config's learnable samplers per batch (from theta = 0, the config's
  /// `training:` settings) before evaluating the batch's environments.
  bool train = false;
  /// Run config keys (dotted paths) and the values that replace theirs: the system's
  /// `overrides:`, then those of its `grid:` combination (applied in this order).
  std::vector<std::pair<std::string, YAML::Node>> overrides;
};

/// The numbers --quick uses instead (an integration test, not the protocol).
struct BenchQuick {
  int environments = 2;         ///< per scenario (one batch when <= batch_size)
  int training_problems = 3;    ///< caps the config's N
  int samples_per_problem = 8;  ///< caps the config's L (and epsilon)
};

/// `ladder:`: scenarios of the bench in order of difficulty, each with its x (bench_ladder.h).
struct BenchLadder {
  std::vector<BenchScenario> scenarios;  ///< empty: no ladder
  std::vector<double> x;                 ///< one per scenario
  std::string label = "x";               ///< the x axis's name, e.g. "objects"
};

struct BenchConfig {
  std::filesystem::path file;
  std::filesystem::path dir;
  std::uint64_t seed = 1;
  std::vector<BenchScenario> scenarios;
  int environments = 50;
  int batch_size = 5;
  std::vector<std::string> compare;  ///< system names; empty: each system's own successes
  std::vector<BenchSystem> systems;
  BenchQuick quick;
  BenchLadder ladder;
  /// `validate_with`: re-check every solved run's final trajectories densely in this
  /// collision plugin (e.g. fcl; "": not re-checked).
  std::string validate_with;

  /// Reads and checks the file, and every system's run config for every scenario (so a
  /// bad one fails before any work). Throws ConfigError naming file:line:key.
  static BenchConfig load(const std::filesystem::path& file);

  /// Set by quickVersion(): systemConfig() then caps the training settings.
  bool quick_mode = false;

  /// The same bench with --quick's numbers.
  BenchConfig quickVersion() const;

  /// The run config file of `system` for `scenario` ("{N}" replaced, resolved against dir).
  std::filesystem::path systemConfigPath(const BenchSystem& system,
                                         const BenchScenario& scenario) const;
  /// That run config, loaded, with the system's overrides and --quick's training caps.
  RunConfig systemConfig(const BenchSystem& system, const BenchScenario& scenario) const;
  /// Number of batches per scenario.
  int batches() const { return (environments + batch_size - 1) / batch_size; }
};

}  // namespace refinery::app
