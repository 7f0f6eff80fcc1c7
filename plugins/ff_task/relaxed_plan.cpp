// h_FF: the relaxed planning graph, its two relaxed plans (FF's layered extraction and
// h_add best supporters) and their helpful actions (see relaxed_plan.h).
#include "ff_task/relaxed_plan.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace refinery::pddl::ff_detail {
namespace {

constexpr long kLongInfinity = std::numeric_limits<long>::max();

}  // namespace

RelaxedPlanGraph::RelaxedPlanGraph(const GroundTask& task, bool negated_atoms) : task_(task) {
  const std::size_t n = task.atoms.size();
  complement_.assign(n, kNoComplement);
  if (negated_atoms) {
    auto note = [&](const GroundCondition& c) {
      for (AtomId a : c.negative)
        if (complement_[a] == kNoComplement) {
          complement_[a] = static_cast<AtomId>(n + negated_.size());
          negated_.push_back(a);
        }
    };
    for (const GroundOperator& op : task.operators) {
      note(op.precondition);
      for (const auto& e : op.effects) note(e.condition);
    }
    note(task.goal);
  }
  const std::size_t total = n + negated_.size();
  pre_of_.resize(total);
  achievers_.resize(total);
  // A condition's relaxed atoms: its positive atoms, and the complement of each negative
  // one (none when negations are not compiled: the relaxation then drops them).
  auto relaxed = [&](std::vector<AtomId> atoms, const GroundCondition& c) {
    for (AtomId a : c.negative)
      if (complement_[a] != kNoComplement) atoms.push_back(complement_[a]);
    return atoms;
  };
  for (std::size_t o = 0; o < task.operators.size(); ++o) {
    const GroundOperator& op = task.operators[o];
    const std::vector<AtomId> op_pre = relaxed(op.precondition.positive, op.precondition);
    std::vector<AtomId> base_add;
    for (const auto& e : op.effects) {
      // Deleting an atom makes its complement true.
      std::vector<AtomId> add = e.add;
      for (AtomId d : e.del)
        if (complement_[d] != kNoComplement) add.push_back(complement_[d]);
      const bool conditional =
          !e.condition.positive.empty() || (negated_atoms && !e.condition.negative.empty());
      if (!conditional) {
        base_add.insert(base_add.end(), add.begin(), add.end());
      } else if (!add.empty()) {
        std::vector<AtomId> pre = relaxed(op_pre, e.condition);
        pre.insert(pre.end(), e.condition.positive.begin(), e.condition.positive.end());
        addAction(o, std::move(pre), std::move(add));
      }
    }
    if (!base_add.empty()) addAction(o, op_pre, std::move(base_add));
  }
  goal_ = relaxed(task.goal.positive, task.goal);
  level_.assign(total, kInfinity);
  marked_.assign(total, 0);
  cost_.assign(total, 0);
  supporter_.assign(total, 0);
  is_goal_.assign(total, 0);
  for (AtomId g : goal_) is_goal_[g] = 1;
  pre_sum_.resize(actions_.size());
  true_stamp_.assign(total, 0);
  true_layer_.assign(total, 0);
  counter_.resize(actions_.size());
  pre_count_.resize(actions_.size());
  for (std::size_t r = 0; r < actions_.size(); ++r)
    pre_count_[r] = static_cast<int>(actions_[r].pre.size());
  action_level_.resize(actions_.size());
  op_used_.assign(task.operators.size(), 0);
}

void RelaxedPlanGraph::addAction(std::size_t op, std::vector<AtomId> pre, std::vector<AtomId> add) {
  std::sort(pre.begin(), pre.end());
  pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  const std::size_t index = actions_.size();
  for (AtomId p : pre) pre_of_[p].push_back(index);
  for (AtomId a : add) achievers_[a].push_back(index);
  if (pre.empty()) no_pre_.push_back(index);
  actions_.push_back(RelaxedAction{op, std::move(pre), std::move(add)});
}

int RelaxedPlanGraph::evaluateAdd(const State& state, std::vector<std::size_t>* helpful) {
  using Entry = std::pair<long, AtomId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::fill(cost_.begin(), cost_.end(), kLongInfinity);
  std::copy(pre_count_.begin(), pre_count_.end(), counter_.begin());
  std::fill(pre_sum_.begin(), pre_sum_.end(), 0);
  for (AtomId a = 0; a < task_.atoms.size(); ++a)
    if (testBit(state, a)) {
      cost_[a] = 0;
      heap.emplace(0, a);
    }
  for (AtomId a : negated_)
    if (!testBit(state, a)) {
      cost_[complement_[a]] = 0;
      heap.emplace(0, complement_[a]);
    }
  auto fire = [&](std::size_t r) {
    const long c = pre_sum_[r] + 1;
    for (AtomId a : actions_[r].add)
      if (c < cost_[a]) {
        cost_[a] = c;
        supporter_[a] = r;
        heap.emplace(c, a);
      }
  };
  for (std::size_t r : no_pre_) fire(r);
  std::size_t goals_open = goal_.size();
  ++stamp_;
  while (!heap.empty() && goals_open > 0) {
    const auto [c, a] = heap.top();
    heap.pop();
    if (c > cost_[a] || marked_[a] == stamp_) continue;
    marked_[a] = stamp_;  // popped: final
    if (is_goal_[a]) --goals_open;
    for (std::size_t r : pre_of_[a]) {
      pre_sum_[r] = std::min(pre_sum_[r] + c, kLongInfinity / 2);
      if (--counter_[r] == 0) fire(r);
    }
  }
  if (goals_open > 0) return kInfinity;
  ++stamp_;
  used_ops_.clear();
  if (helpful != nullptr) helpful->clear();
  stack_.clear();
  for (AtomId g : goal_) stack_.push_back(g);
  while (!stack_.empty()) {
    const AtomId g = stack_.back();
    stack_.pop_back();
    if (cost_[g] == 0 || marked_[g] == stamp_) continue;
    marked_[g] = stamp_;
    const std::size_t r = supporter_[g];
    if (op_used_[actions_[r].op] != stamp_) {
      op_used_[actions_[r].op] = stamp_;
      used_ops_.push_back(actions_[r].op);
      if (helpful != nullptr && pre_sum_[r] == 0) helpful->push_back(actions_[r].op);
    }
    for (AtomId p : actions_[r].pre) stack_.push_back(p);
  }
  int h = 0;
  for (std::size_t o : used_ops_) h += task_.operators[o].goal_operator ? 0 : 1;
  return h;
}

int RelaxedPlanGraph::evaluate(const State& state, std::vector<std::size_t>* helpful) {
  std::fill(level_.begin(), level_.end(), kInfinity);
  std::copy(pre_count_.begin(), pre_count_.end(), counter_.begin());
  std::fill(action_level_.begin(), action_level_.end(), kInfinity);
  layer0_.clear();
  frontier_.clear();
  for (std::size_t w = 0; w < state.size(); ++w) {
    std::uint64_t bits = state[w];
    while (bits != 0) {
      const auto a = static_cast<AtomId>(w * 64 + static_cast<unsigned>(__builtin_ctzll(bits)));
      bits &= bits - 1;
      level_[a] = 0;
      frontier_.push_back(a);
    }
  }
  for (AtomId a : negated_)
    if (!testBit(state, a)) {
      level_[complement_[a]] = 0;
      frontier_.push_back(complement_[a]);
    }
  std::size_t goals_open = 0;
  for (AtomId g : goal_)
    if (level_[g] == kInfinity) ++goals_open;
  int layer = 0;
  bool first = true;
  while (goals_open > 0) {
    next_.clear();
    auto fire = [&](std::size_t r) {
      action_level_[r] = layer;
      if (layer == 0) layer0_.push_back(r);
      for (AtomId a : actions_[r].add)
        if (level_[a] == kInfinity) {
          level_[a] = layer + 1;
          next_.push_back(a);
          if (isGoal(a)) --goals_open;
        }
    };
    if (first) {
      for (std::size_t r : no_pre_) fire(r);
      first = false;
    }
    for (AtomId a : frontier_)
      for (std::size_t r : pre_of_[a])
        if (--counter_[r] == 0) fire(r);
    if (next_.empty()) return kInfinity;
    frontier_.swap(next_);
    ++layer;
  }
  return extract(helpful);
}

int RelaxedPlanGraph::extract(std::vector<std::size_t>* helpful) {
  int max_level = 0;
  for (AtomId g : goal_) max_level = std::max(max_level, level_[g]);
  layers_.assign(static_cast<std::size_t>(max_level) + 1, {});
  ++stamp_;
  // FF's marks: an atom added by an action chosen while processing layer i counts as
  // true at times i and i-1.
  auto trueAt = [&](AtomId a, int time) {
    return true_stamp_[a] == stamp_ && (true_layer_[a] == time || true_layer_[a] == time + 1);
  };
  auto subgoal = [&](AtomId a) {
    if (level_[a] == 0 || marked_[a] == stamp_) return;
    marked_[a] = stamp_;
    layers_[level_[a]].push_back(a);
  };
  for (AtomId g : goal_) subgoal(g);
  used_ops_.clear();
  for (int i = max_level; i >= 1; --i) {
    // Index loop: subgoals of lower layers are appended while this one is processed.
    for (std::size_t k = 0; k < layers_[i].size(); ++k) {
      const AtomId g = layers_[i][k];
      if (trueAt(g, i)) continue;
      // The easiest achiever at the layer before (FF's difficulty: sum of pre levels).
      std::size_t best = 0;
      long best_difficulty = std::numeric_limits<long>::max();
      for (std::size_t r : achievers_[g]) {
        if (action_level_[r] != i - 1) continue;
        long difficulty = 0;
        for (AtomId p : actions_[r].pre) difficulty += level_[p];
        if (difficulty < best_difficulty) {
          best_difficulty = difficulty;
          best = r;
        }
      }
      const RelaxedAction& r = actions_[best];
      if (op_used_[r.op] != stamp_) {
        op_used_[r.op] = stamp_;
        used_ops_.push_back(r.op);
      }
      for (AtomId p : r.pre)
        if (!trueAt(p, i - 1)) subgoal(p);
      for (AtomId a : r.add) {
        true_stamp_[a] = stamp_;
        true_layer_[a] = i;
      }
    }
  }
  if (helpful != nullptr) collectHelpful(*helpful);
  int h = 0;
  for (std::size_t o : used_ops_) h += task_.operators[o].goal_operator ? 0 : 1;
  return h;
}

void RelaxedPlanGraph::collectHelpful(std::vector<std::size_t>& helpful) {
  helpful.clear();
  if (layers_.size() > 1) {
    ++stamp_;
    for (AtomId g : layers_[1]) marked_[g] = stamp_;
    for (std::size_t r : layer0_) {
      const bool useful = std::any_of(actions_[r].add.begin(), actions_[r].add.end(),
                                      [&](AtomId a) { return marked_[a] == stamp_; });
      if (useful && op_used_[actions_[r].op] != stamp_) {
        op_used_[actions_[r].op] = stamp_;
        helpful.push_back(actions_[r].op);
      }
    }
  }
}

}  // namespace refinery::pddl::ff_detail
