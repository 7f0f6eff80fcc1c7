#pragma once
/// @file
/// The FF planner (Hoffmann & Nebel 2001) on a grounded task: h_FF from a relaxed
/// planning graph, enforced hill-climbing with helpful actions, and greedy best-first
/// search with h_FF over all actions as the complete fallback. The "ff" plugin is a thin
/// wrapper around ffSearch(), which lives in the plugin's object library (ff_task_objects)
/// so that tests and benchmarks link it directly.

#include "ff_task/grounding.h"
#include "refinery/deadline.h"
#include "refinery/task_planner.h"

namespace refinery::pddl {

class Task;

struct FfOptions {
  /// Run enforced hill-climbing first (else go straight to best-first search).
  bool ehc = true;
  /// Restrict EHC to helpful actions (FF's pruning; the fallback always uses all).
  bool helpful_actions = true;
  /// When EHC fails, run the complete greedy best-first search. Without it an EHC
  /// failure is status Error (EHC is incomplete, so its failure proves nothing).
  bool fallback = true;
  /// EHC gives up (and the fallback starts) when one breadth-first search for a better
  /// state expands more than this many states; 0 = no limit (FF's original behaviour).
  std::size_t ehc_plateau_limit = 20000;
  /// Best-first search evaluates states when they are expanded rather than generated.
  bool lazy = false;
  /// EHC's relaxed plans from h_add best supporters instead of FF's layered graph.
  bool add_supporters = false;
  /// The relaxed plans of the best-first fallback: FF's layered graph or h_add best
  /// supporters (the default: it solves e.g. depots p05/p06, where the layered graph's
  /// plateaus are too wide).
  enum class Relaxation { Layered, Add };
  Relaxation fallback_heuristic = Relaxation::Add;
  /// The relaxation sees negative preconditions through complement atoms (relaxed_plan.h).
  bool negated_atoms = true;
  /// The plan found loses its detours (plan_elimination.h) before it is returned.
  bool shorten_plan = true;
  /// When the task has a goal agenda (GroundTask::goal_agenda), reach its stages in turn,
  /// each by enforced hill-climbing from where the last one ended, keeping the goals of
  /// the stages before (FF's goal agenda, Koehler & Hoffmann 2000); the stages' plans
  /// joined are shortened as one. When a stage's hill-climbing fails, the whole task is
  /// searched as without an agenda. Needs `ehc`.
  bool goal_agenda = true;
};

/// Grounds `task` and searches. Unsolvable when the relaxed goal is unreachable or the
/// best-first search exhausts the reachable states; Timeout when `deadline` passes.
/// stats.time_s includes grounding. Throws PddlError only for a task it cannot ground.
TaskPlanResult ffSearch(const Task& task, const FfOptions& options, Deadline deadline);
/// The same on an already grounded task.
TaskPlanResult ffSearch(const GroundTask& task, const FfOptions& options, Deadline deadline);

}  // namespace refinery::pddl
