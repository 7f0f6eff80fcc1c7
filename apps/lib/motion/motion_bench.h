#pragma once
// `refinery bench motion DIR`: every MotionBenchMaker-style problem under DIR (pairs
// sceneNNNN.yaml + requestNNNN.yaml: MoveIt PlanningScenes and MotionPlanRequests, in DIR
// itself or in its subfolders, one family per folder) planned as `refinery motion` plans
// one query, each solution re-checked densely in a second collision plugin; the rows, a
// summary per family and overall, and a plot of the planning times.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motion/motion_query.h"

namespace refinery::app {

struct MotionBenchProblem {
  std::string family;  ///< the folder's name ("box_panda")
  std::string id;      ///< "box_panda/0001"
  std::filesystem::path scene;
  std::filesystem::path request;
};

/// The problems under `dir` in a fixed order (family, then number). A scene without its
/// request (or the other way round) is a ConfigError naming it; so is a folder without any.
std::vector<MotionBenchProblem> findMotionProblems(const std::filesystem::path& dir);

struct MotionBenchRow {
  std::string problem;  ///< the problem's id
  std::string family;
  std::string status;              ///< the planner's status, or "bad_input" (the message says why)
  bool solved = false;             ///< solved, and valid where re-checked
  double time_s = 0.0;             ///< planning time, simplification included
  double simplified_time_s = 0.0;  ///< the part of it spent simplifying
  double path_length = 0.0;
  std::size_t states_checked = 0;
  std::optional<bool> validated;  ///< the second plugin's verdict, when asked and solved
  std::string message;
};

struct MotionBenchSummary {
  std::string family;  ///< "all" for every problem
  std::size_t problems = 0;
  std::size_t solved = 0;
  std::size_t invalid = 0;  ///< solutions the second collision plugin found in collision
  std::size_t bad_input = 0;
  // Over the solved problems (unset without any).
  std::optional<double> median_s, mean_s, p95_s, max_s;
};

struct MotionBenchOptions {
  /// Robot, group, plugins, validation, seed and time limit of every query; its scene and
  /// request are each problem's.
  MotionQuery query;
  int jobs = 1;
  std::vector<std::filesystem::path> plugin_paths;  ///< searched first for the plugins
  /// Called after each problem, from the worker that ran it (under a lock): done so far.
  std::function<void(const MotionBenchRow&, int done, int total)> on_row;
};

/// Runs every problem. Bad input in one problem's files is that row's status, not the end
/// of the bench.
std::vector<MotionBenchRow> runMotionBench(const std::vector<MotionBenchProblem>& problems,
                                           const MotionBenchOptions& options);

/// One summary per family (in the problems' order), then "all".
std::vector<MotionBenchSummary> summarizeMotionBench(const std::vector<MotionBenchRow>& rows);

/// problems.csv: problem,family,status,solved,time_s,simplified_time_s,path_length,
/// states_checked,validated (one row per problem).
std::string motionBenchCsv(const std::vector<MotionBenchRow>& rows);
/// summary.json and summary.md (`about`: robot, plugins, machine, for the header).
std::string motionSummaryJson(const std::vector<MotionBenchSummary>& summaries,
                              const std::string& about);
std::string motionSummaryMarkdown(const std::vector<MotionBenchSummary>& summaries,
                                  const std::string& about);
/// times.svg: per family, the share of problems solved within t (log t axis).
std::string motionTimesSvg(const std::vector<MotionBenchRow>& rows, const std::string& title);

}  // namespace refinery::app
