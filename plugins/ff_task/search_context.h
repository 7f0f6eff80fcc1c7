#pragma once
/// @file
/// Private to the FF search: what its searches share (the task, the options, the result
/// they fill in, the heuristic, the state registry, successor generation and the plan
/// read back from a goal state), and the searches themselves, each in its own file.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ff_task/ff_search.h"
#include "ff_task/grounding.h"
#include "ff_task/relaxed_plan.h"
#include "ff_task/state_registry.h"
#include "refinery/deadline.h"
#include "refinery/task_planner.h"

namespace refinery::pddl::ff_detail {

class SearchContext {
 public:
  /// `task` and `result` must outlive this.
  SearchContext(const GroundTask& task, const FfOptions& options, Deadline deadline,
                TaskPlanResult& result);

  /// h_FF of `s` with the relaxation of the current phase (EHC or the fallback),
  /// counted in the statistics; `helpful` gets the helpful actions (when not null).
  int evaluate(const State& s, std::vector<std::size_t>* helpful);
  /// True (and the result set to Timeout) when the deadline has passed; looks at the
  /// clock every 64th call only.
  bool timedOut();
  void unsolvable(const std::string& why);
  /// The operators applicable in `s`, into `out`.
  void applicable(const State& s, std::vector<std::size_t>& out) const;
  /// The result set to Solved, with the plan along the parent links from `goal`.
  void solved(std::uint32_t goal);
  /// The result set to Solved with the plan `ops` (operator indices), shortened first
  /// when the options say so; `plan_ops` keeps the operators of the plan returned.
  void solved(std::vector<std::size_t> ops);

  /// The plan of the last solved() as operator indices (goal operators included).
  std::vector<std::size_t> plan_ops;

  const GroundTask& task;
  const FfOptions options;
  TaskPlanResult& result;
  StateRegistry registry;
  /// In the best-first search (which may use another heuristic than EHC).
  bool fallback = false;

 private:
  Deadline deadline_;
  RelaxedPlanGraph rpg_;
  std::vector<std::vector<std::size_t>> by_atom_;
  std::vector<std::size_t> no_pre_;
  std::uint64_t ticks_ = 0;
};

/// FF's enforced hill-climbing from `start` (with h `h_start`). True when it solved the
/// task; false when a breadth-first search for a better state failed or on timeout.
bool enforcedHillClimbing(SearchContext& context, std::uint32_t start, int h_start);

/// Greedy best-first search on h_FF (complete; sets the result either way).
void greedyBestFirst(SearchContext& context, std::uint32_t start, int h_start);

/// The same with lazy evaluation: states are evaluated when expanded.
void lazyGreedyBestFirst(SearchContext& context, std::uint32_t start, int h_start);

}  // namespace refinery::pddl::ff_detail
