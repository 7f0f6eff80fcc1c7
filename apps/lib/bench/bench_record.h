#pragma once
/// @file
/// What `refinery bench` records of one run (a line of runs.jsonl) and of one training batch.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_scenario.h"
#include "refinery/learning/trainer.h"

namespace refinery::app {

/// The path quality of one piece of a solved run's motion (refinery/path_length.h).
struct BenchPathRecord {
  std::string phase;
  std::string group;
  double length = 0.0;    ///< metres (planar base) or radians
  double straight = 0.0;  ///< the straight line's, the lower bound
};

/// One system on one test environment. The counts are those of the final refinement
/// (RunOutcome::final_refinement, as Table I measures).
struct BenchRunRecord {
  std::string system;
  std::size_t system_index = 0;  ///< order of the system in the bench config
  BenchScenario scenario;        ///< a JSON number in runs.jsonl, or a string for a named one
  int environment = 0;           ///< 0-based index within the scenario
  std::uint64_t env_seed = 0;
  int batch = 0;
  /// The session's status ("solved", "refinement_failed", "task_planning_failed",
  /// "timeout") or "not_run": interrupted, or cut by --time-limit, before it finished.
  std::string status = "not_run";
  bool solved = false;
  std::size_t mp_calls = 0;
  double mp_time_s = 0.0;
  double wall_time_s = 0.0;
  int task_plans = 0;
  /// Symbolic steps of the last plan (RunOutcome::plan). Empty when read from a runs.jsonl
  /// written before it was recorded; such a run counts in no plan length average.
  std::optional<std::size_t> plan_length;
  /// The final refinement's work beside its MP calls (RefinementStats): straight pieces
  /// checked before a transit, and collision checks of the pieces and MP calls.
  std::size_t straight_checks = 0;
  std::size_t collision_checks = 0;
  /// MP calls of every refinement of the run (RunOutcome::all_refinements), the failed
  /// ones before a replan too. Empty when read from a runs.jsonl written before it was.
  std::optional<std::size_t> total_mp_calls;
  std::vector<BenchPathRecord> paths;  ///< of the final trajectories, in plan order
  /// With the bench's `validate_with`: whether a solved run's final trajectories pass the
  /// dense re-check in that collision plugin (unset: not checked, or not solved), and
  /// where not, the first collision it found.
  std::optional<bool> validated;
  std::string validation;

  bool ran() const { return status != "not_run"; }
  /// One line of JSON (no newline): system, scenario, env, env_seed, batch, status, solved,
  /// mp_calls, mp_time_s, wall_time_s, task_plans, straight_checks, collision_checks,
  /// paths ([{phase, group, length, straight_line}], rounded to 0.1 mm / 0.1 mrad so that
  /// the line is stable), plan_length (0 for a run not run), total_mp_calls, and validated
  /// and validation
  /// where the run was re-checked
  std::string jsonLine() const;
  /// The record of a jsonLine() (system_index is not in the line: the caller sets it).
  /// Throws Error naming the missing or malformed key.
  static BenchRunRecord fromJson(const std::string& line);
};

/// Sorts by system order, scenario, environment: the order of every output file.
void sortBenchRuns(std::vector<BenchRunRecord>& runs);

/// One training batch of a learning system.
struct BenchTrainingRecord {
  std::string system;
  BenchScenario scenario;
  int batch = 0;
  std::uint64_t seed = 0;
  int problems_done = 0;
  int problems = 0;
  bool finished = false;  ///< false when interrupted or cut by --time-limit
  double wall_time_s = 0.0;
  std::string weights_file;  ///< where its weights were written ("" when not finished)
  /// Its episodes (empty when the weights were reused by --resume).
  std::vector<EpisodeRecord> episodes;
};

}  // namespace refinery::app
