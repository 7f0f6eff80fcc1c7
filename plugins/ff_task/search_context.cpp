// What the FF searches share: heuristic evaluation, the deadline, successor generation
// and the plan read back from a goal state (see search_context.h).
#include "ff_task/search_context.h"

#include <algorithm>
#include <utility>

#include "ff_task/plan_elimination.h"

namespace refinery::pddl::ff_detail {

SearchContext::SearchContext(const GroundTask& ground_task, const FfOptions& ff_options,
                             Deadline deadline, TaskPlanResult& out)
    : task(ground_task),
      options(ff_options),
      result(out),
      registry(ground_task.words()),
      deadline_(deadline),
      rpg_(ground_task, ff_options.negated_atoms) {
  // Successor generation: each operator is listed under its first positive
  // precondition, so only the operators of atoms that are true get tested.
  by_atom_.resize(task.atoms.size());
  for (std::size_t o = 0; o < task.operators.size(); ++o) {
    const auto& pre = task.operators[o].precondition.positive;
    if (pre.empty()) {
      no_pre_.push_back(o);
    } else {
      by_atom_[pre.front()].push_back(o);
    }
  }
}

int SearchContext::evaluate(const State& s, std::vector<std::size_t>* helpful) {
  ++result.stats.evaluated;
  const bool add =
      fallback ? options.fallback_heuristic == FfOptions::Relaxation::Add : options.add_supporters;
  int h = add ? rpg_.evaluateAdd(s, helpful) : rpg_.evaluate(s, helpful);
  // Without complement atoms negative goals are invisible to the relaxation; a non-goal
  // state is never 0.
  if (h == 0 && !holds(task.goal, s)) h = 1;
  return h;
}

bool SearchContext::timedOut() {
  if ((++ticks_ & 63) != 0 || !deadline_.expired()) return false;
  result.status = TaskPlanStatus::Timeout;
  result.message = "the deadline passed during the search";
  return true;
}

void SearchContext::unsolvable(const std::string& why) {
  result.status = TaskPlanStatus::Unsolvable;
  result.message = why;
}

void SearchContext::applicable(const State& s, std::vector<std::size_t>& out) const {
  out.clear();
  for (std::size_t o : no_pre_)
    if (holds(task.operators[o].precondition, s)) out.push_back(o);
  for (std::size_t w = 0; w < s.size(); ++w) {
    std::uint64_t bits = s[w];
    while (bits != 0) {
      const auto a = static_cast<AtomId>(w * 64 + static_cast<unsigned>(__builtin_ctzll(bits)));
      bits &= bits - 1;
      for (std::size_t o : by_atom_[a])
        if (holds(task.operators[o].precondition, s)) out.push_back(o);
    }
  }
}

void SearchContext::solved(std::uint32_t goal) {
  std::vector<std::size_t> ops;
  for (std::uint32_t id = goal; registry.parent(id) != kNoParent; id = registry.parent(id))
    ops.push_back(registry.op(id));
  std::reverse(ops.begin(), ops.end());
  solved(std::move(ops));
}

void SearchContext::solved(std::vector<std::size_t> ops) {
  if (options.shorten_plan) {
    ops = shortenPlan(task, std::move(ops), [this](const State& s, std::vector<std::size_t>& out) {
      applicable(s, out);
    });
  }
  result.status = TaskPlanStatus::Solved;
  result.plan.clear();
  result.cost = 0.0;
  for (std::size_t o : ops) {
    const GroundOperator& op = task.operators[o];
    if (op.goal_operator) continue;
    result.plan.push_back(PlanStep{op.name, op.args});
    result.cost += op.cost;
  }
  plan_ops = std::move(ops);
}

}  // namespace refinery::pddl::ff_detail
