// FF: h_FF, enforced hill-climbing with helpful actions, greedy best-first fallback. This
// file runs the phases; the heuristic is in relaxed_plan.cpp, what the searches share in
// search_context.cpp, the searches in enforced_hill_climbing.cpp and best_first.cpp.
#include "ff_task/ff_search.h"

#include <chrono>

#include "ff_task/search_context.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl {
namespace {

using ff_detail::kInfinity;
using ff_detail::kNoOp;
using ff_detail::kNoParent;
using ff_detail::SearchContext;

/// EHC first (unless off), then the best-first fallback (unless off) when EHC fails.
void run(SearchContext& context) {
  if (context.task.goal_impossible) {
    context.result.unreachable_goals = context.task.unreachable_goals;
    return context.unsolvable("the goal can never hold");
  }
  const auto [start, fresh] = context.registry.insert(initialState(context.task), kNoParent, kNoOp);
  (void)fresh;
  std::vector<std::size_t> helpful;
  const int h0 = context.evaluate(context.registry.get(start), &helpful);
  if (h0 == kInfinity) return context.unsolvable("the goal is unreachable even ignoring deletes");
  if (context.options.ehc) {
    if (ff_detail::enforcedHillClimbing(context, start, h0)) return;
    if (context.result.status == TaskPlanStatus::Timeout) return;
    if (!context.options.fallback) {
      // EHC is incomplete: its failure proves nothing, so this is not "unsolvable".
      context.result.status = TaskPlanStatus::Error;
      context.result.message = "enforced hill-climbing failed and the fallback is off";
      return;
    }
  }
  context.fallback = true;
  // The fallback may use another relaxation than EHC: evaluate the start again.
  const int h_fallback = context.evaluate(context.registry.get(start), nullptr);
  if (h_fallback == kInfinity)
    return context.unsolvable("the goal is unreachable even ignoring deletes");
  if (context.options.lazy) {
    ff_detail::lazyGreedyBestFirst(context, start, h_fallback);
  } else {
    ff_detail::greedyBestFirst(context, start, h_fallback);
  }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TaskPlanResult ffSearch(const GroundTask& task, const FfOptions& options, Deadline deadline) {
  const auto start = std::chrono::steady_clock::now();
  TaskPlanResult result;
  SearchContext context(task, options, deadline, result);
  run(context);
  result.stats.time_s = secondsSince(start);
  return result;
}

TaskPlanResult ffSearch(const Task& task, const FfOptions& options, Deadline deadline) {
  const auto start = std::chrono::steady_clock::now();
  const GroundTask ground_task = ground(task);
  TaskPlanResult result;
  if (deadline.expired()) {
    result.status = TaskPlanStatus::Timeout;
    result.message = "the deadline passed while grounding";
  } else {
    SearchContext context(ground_task, options, deadline, result);
    run(context);
  }
  result.stats.time_s = secondsSince(start);
  return result;
}

}  // namespace refinery::pddl
