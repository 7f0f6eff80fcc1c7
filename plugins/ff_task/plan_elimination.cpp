// Plan post-processing: cycles, shortcuts, greedy action elimination (see
// plan_elimination.h).
#include "ff_task/plan_elimination.h"

#include <algorithm>
#include <map>
#include <utility>

namespace refinery::pddl {
namespace {

/// The longest stretch a shortcut replaces.
constexpr std::size_t kShortcutSpan = 3;

/// states[i] is the state before plan[i]; states[plan.size()] the final one.
std::vector<State> statesAlong(const GroundTask& task, const std::vector<std::size_t>& plan) {
  std::vector<State> states;
  states.reserve(plan.size() + 1);
  states.push_back(initialState(task));
  for (std::size_t o : plan) states.push_back(pddl::apply(task.operators[o], states.back()));
  return states;
}

/// Cuts out every stretch plan[i..j) with states[i] == states[j]. True when it cut one.
bool cutCycles(const GroundTask& task, std::vector<std::size_t>& plan) {
  const std::vector<State> states = statesAlong(task, plan);
  std::map<State, std::size_t> last_seen;  // a state -> the last step index it is met at
  for (std::size_t i = 0; i < states.size(); ++i) last_seen[states[i]] = i;
  std::vector<std::size_t> shorter;
  for (std::size_t i = 0; i < plan.size();) {
    const std::size_t j = last_seen[states[i]];
    if (j > i) {
      i = j;  // states[j] == states[i]: plan[i..j) changes nothing
      continue;
    }
    shorter.push_back(plan[i]);
    ++i;
  }
  if (shorter.size() == plan.size()) return false;
  plan = std::move(shorter);
  return true;
}

/// Replaces one stretch plan[i..j) (2 <= j - i <= kShortcutSpan) by a single operator
/// from states[i] to states[j]. True when it replaced one.
bool takeShortcut(const GroundTask& task, std::vector<std::size_t>& plan,
                  const ApplicableOperators& applicable) {
  const std::vector<State> states = statesAlong(task, plan);
  std::vector<std::size_t> ops;
  for (std::size_t i = 0; i + 2 <= plan.size(); ++i) {
    applicable(states[i], ops);
    for (std::size_t j = std::min(plan.size(), i + kShortcutSpan); j >= i + 2; --j) {
      for (std::size_t o : ops) {
        if (pddl::apply(task.operators[o], states[i]) != states[j]) continue;
        plan.erase(plan.begin() + static_cast<std::ptrdiff_t>(i + 1),
                   plan.begin() + static_cast<std::ptrdiff_t>(j));
        plan[i] = o;
        return true;
      }
    }
  }
  return false;
}

/// Plays `plan` from `state` without plan[skip]; every later action whose precondition
/// fails is dropped too (keep[j] = 0). True when the goal holds at the end.
bool reachesGoalWithout(const GroundTask& task, const std::vector<std::size_t>& plan,
                        std::size_t skip, State state, std::vector<char>& keep) {
  keep.assign(plan.size(), 1);
  keep[skip] = 0;
  for (std::size_t j = skip + 1; j < plan.size(); ++j) {
    const GroundOperator& op = task.operators[plan[j]];
    if (holds(op.precondition, state)) {
      state = pddl::apply(op, state);
    } else {
      keep[j] = 0;
    }
  }
  return holds(task.goal, state);
}

/// One pass of greedy action elimination. True when it removed an action.
bool eliminateActions(const GroundTask& task, std::vector<std::size_t>& plan) {
  bool removed = false;
  std::vector<char> keep;
  State before = initialState(task);  // the state before plan[i]
  for (std::size_t i = 0; i < plan.size();) {
    if (reachesGoalWithout(task, plan, i, before, keep)) {
      std::vector<std::size_t> shorter;
      for (std::size_t j = 0; j < plan.size(); ++j)
        if (keep[j] != 0) shorter.push_back(plan[j]);
      plan = std::move(shorter);
      removed = true;  // plan[i] is now another action, still after `before`
    } else {
      before = pddl::apply(task.operators[plan[i]], before);
      ++i;
    }
  }
  return removed;
}

}  // namespace

std::vector<std::size_t> shortenPlan(const GroundTask& task, std::vector<std::size_t> plan,
                                     const ApplicableOperators& applicable) {
  // Each rewrite shortens the plan, so this ends.
  while (cutCycles(task, plan) || takeShortcut(task, plan, applicable) ||
         eliminateActions(task, plan)) {
  }
  return plan;
}

}  // namespace refinery::pddl
