// FF: h_FF, enforced hill-climbing with helpful actions, greedy best-first fallback, and the
// goal agenda's stages before them when the task has one. This file runs the phases; the
// heuristic is in relaxed_plan.cpp, what the searches share in search_context.cpp, the
// searches in enforced_hill_climbing.cpp and best_first.cpp.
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

void addStatistics(SearchStatistics& total, const SearchStatistics& part) {
  total.expanded += part.expanded;
  total.evaluated += part.evaluated;
  total.generated += part.generated;
}

/// The goal agenda (FfOptions::goal_agenda): each stage reached by EHC from where the one
/// before ended, with the goals of every stage so far, the last one with the whole goal;
/// the joined plan shortened on the whole task. False (and `result` holds only the
/// statistics) when a stage's EHC fails: the caller then searches the whole task.
bool searchByAgenda(const GroundTask& task, const FfOptions& options, Deadline deadline,
                    TaskPlanResult& result) {
  FfOptions stage_options = options;
  stage_options.fallback = false;      // a stage that EHC cannot do: the whole task instead
  stage_options.shorten_plan = false;  // the joined plan is shortened as one
  GroundTask stage_task = task;
  State state = initialState(task);
  std::vector<AtomId> goal_so_far;
  std::vector<std::size_t> plan;
  for (std::size_t i = 0; i < task.goal_agenda.size(); ++i) {
    const auto& stage = task.goal_agenda[i];
    goal_so_far.insert(goal_so_far.end(), stage.begin(), stage.end());
    if (i + 1 == task.goal_agenda.size()) {
      stage_task.goal = task.goal;  // the last stage: the whole goal, negative atoms too
    } else {
      stage_task.goal = GroundCondition{goal_so_far, {}};
    }
    if (holds(stage_task.goal, state)) continue;
    stage_task.init.clear();
    for (AtomId a = 0; a < task.atoms.size(); ++a)
      if (testBit(state, a)) stage_task.init.push_back(a);
    TaskPlanResult stage_result;
    SearchContext context(stage_task, stage_options, deadline, stage_result);
    run(context);
    addStatistics(result.stats, stage_result.stats);
    if (stage_result.status == TaskPlanStatus::Timeout) {
      result.status = TaskPlanStatus::Timeout;
      result.message = stage_result.message;
      return true;
    }
    if (!stage_result.solved()) return false;
    for (std::size_t o : context.plan_ops) {
      state = pddl::apply(task.operators[o], state);
      plan.push_back(o);
    }
  }
  SearchContext whole(task, options, deadline, result);
  whole.solved(std::move(plan));
  return true;
}

/// The agenda first when there is one (and EHC to reach its stages), else or when it
/// fails, the whole task.
void search(const GroundTask& task, const FfOptions& options, Deadline deadline,
            TaskPlanResult& result) {
  if (options.goal_agenda && options.ehc && task.goal_agenda.size() > 1 && !task.goal_impossible &&
      searchByAgenda(task, options, deadline, result))
    return;
  SearchContext context(task, options, deadline, result);  // adds to the agenda's statistics
  run(context);
}

}  // namespace

TaskPlanResult ffSearch(const GroundTask& task, const FfOptions& options, Deadline deadline) {
  const auto start = std::chrono::steady_clock::now();
  TaskPlanResult result;
  search(task, options, deadline, result);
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
    search(ground_task, options, deadline, result);
  }
  result.stats.time_s = secondsSince(start);
  return result;
}

}  // namespace refinery::pddl
