// FF: h_FF, enforced hill-climbing with helpful actions, greedy best-first fallback.
#include "ff_task/ff_search.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "refinery/pddl/task.h"

namespace refinery::pddl {
namespace {

constexpr int kInfinity = std::numeric_limits<int>::max();
constexpr long kLongInfinity = std::numeric_limits<long>::max();

/// The delete relaxation: one relaxed action per operator (its unconditional adds) and
/// one per conditional effect (precondition plus effect condition; negative literals are
/// dropped, which keeps it a relaxation).
class RelaxedPlanGraph {
 public:
  explicit RelaxedPlanGraph(const GroundTask& task) : task_(task) {
    const std::size_t n = task.atoms.size();
    pre_of_.resize(n);
    achievers_.resize(n);
    for (std::size_t o = 0; o < task.operators.size(); ++o) {
      const GroundOperator& op = task.operators[o];
      std::vector<AtomId> base_add;
      for (const auto& e : op.effects) {
        if (e.condition.positive.empty()) {
          base_add.insert(base_add.end(), e.add.begin(), e.add.end());
        } else if (!e.add.empty()) {
          std::vector<AtomId> pre = op.precondition.positive;
          pre.insert(pre.end(), e.condition.positive.begin(), e.condition.positive.end());
          addAction(o, std::move(pre), e.add);
        }
      }
      if (!base_add.empty()) addAction(o, op.precondition.positive, std::move(base_add));
    }
    level_.assign(n, kInfinity);
    marked_.assign(n, 0);
    cost_.assign(n, 0);
    supporter_.assign(n, 0);
    is_goal_.assign(n, 0);
    for (AtomId g : task.goal.positive) is_goal_[g] = 1;
    pre_sum_.resize(actions_.size());
    true_stamp_.assign(n, 0);
    true_layer_.assign(n, 0);
    counter_.resize(actions_.size());
    pre_count_.resize(actions_.size());
    for (std::size_t r = 0; r < actions_.size(); ++r)
      pre_count_[r] = static_cast<int>(actions_[r].pre.size());
    action_level_.resize(actions_.size());
    op_used_.assign(task.operators.size(), 0);
  }

  /// h_FF with h_add best supporters (as in Fast Downward's FF heuristic): the relaxed
  /// plan is the union of best supporters back from the goals; helpful actions are its
  /// actions that are applicable in `state`.
  int evaluateAdd(const State& state, std::vector<std::size_t>* helpful) {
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
    std::size_t goals_open = task_.goal.positive.size();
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
    for (AtomId g : task_.goal.positive) stack_.push_back(g);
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

  /// h_FF of `state` (kInfinity when the goal is relaxed-unreachable). Fills `helpful`
  /// with the operators applicable in `state` that achieve a layer-1 subgoal.
  int evaluate(const State& state, std::vector<std::size_t>* helpful) {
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
    std::size_t goals_open = 0;
    for (AtomId g : task_.goal.positive)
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

 private:
  struct RelaxedAction {
    std::size_t op;
    std::vector<AtomId> pre;
    std::vector<AtomId> add;
  };

  void addAction(std::size_t op, std::vector<AtomId> pre, std::vector<AtomId> add) {
    std::sort(pre.begin(), pre.end());
    pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
    const std::size_t index = actions_.size();
    for (AtomId p : pre) pre_of_[p].push_back(index);
    for (AtomId a : add) achievers_[a].push_back(index);
    if (pre.empty()) no_pre_.push_back(index);
    actions_.push_back(RelaxedAction{op, std::move(pre), std::move(add)});
  }

  bool isGoal(AtomId a) const { return is_goal_[a] != 0; }

  int extract(std::vector<std::size_t>* helpful) {
    int max_level = 0;
    for (AtomId g : task_.goal.positive) max_level = std::max(max_level, level_[g]);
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
    for (AtomId g : task_.goal.positive) subgoal(g);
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
    if (helpful != nullptr) {
      helpful->clear();
      if (layers_.size() > 1) {
        ++stamp_;
        for (AtomId g : layers_[1]) marked_[g] = stamp_;
        for (std::size_t r : layer0_) {
          const bool useful = std::any_of(actions_[r].add.begin(), actions_[r].add.end(),
                                          [&](AtomId a) { return marked_[a] == stamp_; });
          if (useful && op_used_[actions_[r].op] != stamp_) {
            op_used_[actions_[r].op] = stamp_;
            helpful->push_back(actions_[r].op);
          }
        }
      }
    }
    int h = 0;
    for (std::size_t o : used_ops_) h += task_.operators[o].goal_operator ? 0 : 1;
    return h;
  }

  const GroundTask& task_;
  std::vector<RelaxedAction> actions_;
  std::vector<std::vector<std::size_t>> pre_of_;
  std::vector<std::vector<std::size_t>> achievers_;
  std::vector<std::size_t> no_pre_;
  std::vector<int> level_;
  std::vector<int> counter_;
  std::vector<int> pre_count_;
  std::vector<std::size_t> layer0_;  ///< relaxed actions applicable in the evaluated state
  std::vector<int> action_level_;
  std::vector<unsigned> marked_;
  std::vector<long> cost_;
  std::vector<std::size_t> supporter_;
  std::vector<char> is_goal_;
  std::vector<long> pre_sum_;
  std::vector<AtomId> stack_;
  std::vector<unsigned> true_stamp_;
  std::vector<int> true_layer_;
  std::vector<unsigned> op_used_;
  unsigned stamp_ = 0;
  std::vector<AtomId> frontier_;
  std::vector<AtomId> next_;
  std::vector<std::vector<AtomId>> layers_;
  std::vector<std::size_t> used_ops_;
};

/// Every state seen, stored once; a state's parent link gives a path from the start.
class StateRegistry {
 public:
  explicit StateRegistry(std::size_t words)
      : words_(std::max<std::size_t>(words, 1)), set_(1024, Hash{this}, Equal{this}) {}

  /// The id of `state`, inserting it (with its parent link) when new.
  std::pair<std::uint32_t, bool> insert(const State& state, std::uint32_t parent, std::size_t op) {
    const auto id = static_cast<std::uint32_t>(parents_.size());
    pool_.insert(pool_.end(), state.begin(), state.end());
    if (state.size() < words_) pool_.resize(pool_.size() + words_ - state.size(), 0);
    const auto [it, fresh] = set_.insert(id);
    if (!fresh) {
      pool_.resize(pool_.size() - words_);
      return {*it, false};
    }
    parents_.push_back(parent);
    ops_.push_back(op);
    return {id, true};
  }

  State get(std::uint32_t id) const {
    return State(pool_.begin() + static_cast<std::ptrdiff_t>(id * words_),
                 pool_.begin() + static_cast<std::ptrdiff_t>((id + 1) * words_));
  }
  std::uint32_t parent(std::uint32_t id) const { return parents_[id]; }
  std::size_t op(std::uint32_t id) const { return ops_[id]; }
  std::size_t size() const { return parents_.size(); }

 private:
  struct Hash {
    const StateRegistry* r;
    std::size_t operator()(std::uint32_t id) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ull;
      const std::uint64_t* w = r->pool_.data() + id * r->words_;
      for (std::size_t i = 0; i < r->words_; ++i) {
        h ^= w[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      }
      return static_cast<std::size_t>(h);
    }
  };
  struct Equal {
    const StateRegistry* r;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      return std::equal(r->pool_.begin() + static_cast<std::ptrdiff_t>(a * r->words_),
                        r->pool_.begin() + static_cast<std::ptrdiff_t>((a + 1) * r->words_),
                        r->pool_.begin() + static_cast<std::ptrdiff_t>(b * r->words_));
    }
  };
  std::size_t words_;
  std::vector<std::uint64_t> pool_;
  std::vector<std::uint32_t> parents_;
  std::vector<std::size_t> ops_;
  std::unordered_set<std::uint32_t, Hash, Equal> set_;
};

constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kNoOp = std::numeric_limits<std::size_t>::max();

class FfSearch {
 public:
  FfSearch(const GroundTask& task, const FfOptions& options, Deadline deadline,
           TaskPlanResult& result)
      : task_(task),
        options_(options),
        deadline_(deadline),
        result_(result),
        rpg_(task),
        registry_(task.words()) {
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

  void run() {
    if (task_.goal_impossible) return unsolvable("the goal can never hold");
    const auto [start, fresh] = registry_.insert(initialState(task_), kNoParent, kNoOp);
    (void)fresh;
    std::vector<std::size_t> helpful;
    const int h0 = evaluate(registry_.get(start), &helpful);
    if (h0 == kInfinity) return unsolvable("the goal is unreachable even ignoring deletes");
    if (options_.ehc) {
      if (enforcedHillClimbing(start, h0)) return;
      if (result_.status == TaskPlanStatus::Timeout) return;
      if (!options_.fallback) {
        // EHC is incomplete: its failure proves nothing, so this is not "unsolvable".
        result_.status = TaskPlanStatus::Error;
        result_.message = "enforced hill-climbing failed and the fallback is off";
        return;
      }
    }
    fallback_ = true;
    // The fallback may use another relaxation than EHC: evaluate the start again.
    const int h_fallback = evaluate(registry_.get(start), nullptr);
    if (h_fallback == kInfinity) return unsolvable("the goal is unreachable even ignoring deletes");
    if (options_.lazy) {
      lazyGreedyBestFirst(start, h_fallback);
    } else {
      greedyBestFirst(start, h_fallback);
    }
  }

 private:
  int evaluate(const State& s, std::vector<std::size_t>* helpful) {
    ++result_.stats.evaluated;
    const bool add = fallback_ ? options_.fallback_heuristic == FfOptions::Relaxation::Add
                               : options_.add_supporters;
    int h = add ? rpg_.evaluateAdd(s, helpful) : rpg_.evaluate(s, helpful);
    // Negative goals are invisible to the relaxation; a non-goal state is never 0.
    if (h == 0 && !holds(task_.goal, s)) h = 1;
    return h;
  }

  bool timedOut() {
    if ((++ticks_ & 63) != 0 || !deadline_.expired()) return false;
    result_.status = TaskPlanStatus::Timeout;
    result_.message = "the deadline passed during the search";
    return true;
  }

  void unsolvable(const std::string& why) {
    result_.status = TaskPlanStatus::Unsolvable;
    result_.message = why;
  }

  void applicable(const State& s, std::vector<std::size_t>& out) const {
    out.clear();
    for (std::size_t o : no_pre_)
      if (holds(task_.operators[o].precondition, s)) out.push_back(o);
    for (std::size_t w = 0; w < s.size(); ++w) {
      std::uint64_t bits = s[w];
      while (bits != 0) {
        const auto a = static_cast<AtomId>(w * 64 + static_cast<unsigned>(__builtin_ctzll(bits)));
        bits &= bits - 1;
        for (std::size_t o : by_atom_[a])
          if (holds(task_.operators[o].precondition, s)) out.push_back(o);
      }
    }
  }

  void solved(std::uint32_t goal) {
    std::vector<std::size_t> ops;
    for (std::uint32_t id = goal; registry_.parent(id) != kNoParent; id = registry_.parent(id))
      ops.push_back(registry_.op(id));
    std::reverse(ops.begin(), ops.end());
    result_.status = TaskPlanStatus::Solved;
    result_.plan.clear();
    result_.cost = 0.0;
    for (std::size_t o : ops) {
      const GroundOperator& op = task_.operators[o];
      if (op.goal_operator) continue;
      result_.plan.push_back(PlanStep{op.name, op.args});
      result_.cost += op.cost;
    }
  }

  /// FF's EHC: from the current state, breadth-first over helpful successors until a
  /// strictly better one. False when a breadth-first search runs dry (or on timeout).
  bool enforcedHillClimbing(std::uint32_t start, int h_start) {
    std::uint32_t current = start;
    int h_current = h_start;
    std::vector<std::size_t> ops;
    std::vector<std::size_t> helpful;
    std::unordered_set<std::uint32_t> seen;
    struct Entry {
      std::uint32_t id;
      std::vector<std::size_t> helpful;
    };
    std::deque<Entry> queue;
    State state = registry_.get(current);
    evaluate(state, &helpful);
    while (!holds(task_.goal, state)) {
      seen.clear();
      seen.insert(current);
      queue.clear();
      queue.push_back(Entry{current, helpful});
      bool improved = false;
      std::size_t plateau = 0;
      while (!queue.empty() && !improved) {
        if (timedOut()) return false;
        if (options_.ehc_plateau_limit > 0 && ++plateau > options_.ehc_plateau_limit) return false;
        Entry entry = std::move(queue.front());
        queue.pop_front();
        const State s = registry_.get(entry.id);
        ++result_.stats.expanded;
        if (options_.helpful_actions) {
          ops = entry.helpful;
        } else {
          applicable(s, ops);
        }
        for (std::size_t o : ops) {
          if (!holds(task_.operators[o].precondition, s)) continue;
          ++result_.stats.generated;
          State next = apply(task_.operators[o], s);
          const auto [id, fresh] = registry_.insert(next, entry.id, o);
          (void)fresh;
          if (!seen.insert(id).second) continue;
          const int h = evaluate(next, &helpful);
          if (h == kInfinity) continue;
          if (h < h_current) {
            current = id;
            h_current = h;
            state = std::move(next);
            improved = true;
            break;
          }
          queue.push_back(Entry{id, helpful});
        }
      }
      if (!improved) return false;
    }
    solved(current);
    return true;
  }

  /// Greedy best-first search on h_FF over all applicable operators; complete on the
  /// finite state space (duplicates are not reopened). Successors reached by helpful
  /// actions also enter a second, preferred open list, and the two are popped in turn
  /// (a search order, not a pruning: every successor is in the main list).
  void greedyBestFirst(std::uint32_t start, int h_start) {
    using Item = std::tuple<int, std::uint64_t, std::uint32_t>;  // h, FIFO tie-break, id
    using Open = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;
    Open open;
    Open preferred;
    std::uint64_t order = 0;
    // States met during EHC are in the registry already; this search tracks its own.
    std::unordered_set<std::uint32_t> seen{start};
    std::unordered_set<std::uint32_t> expanded;
    std::unordered_map<std::uint32_t, std::vector<std::size_t>> helpful_of;
    std::vector<std::size_t> helpful;
    evaluate(registry_.get(start), &helpful);
    helpful_of[start] = helpful;
    open.emplace(h_start, order++, start);
    std::vector<std::size_t> ops;
    std::vector<char> is_helpful(task_.operators.size(), 0);
    bool take_preferred = false;
    int best_h = h_start;
    int boost = 0;
    while (!open.empty() || !preferred.empty()) {
      if (timedOut()) return;
      // Alternate, and favour the preferred list for a while after each new best h
      // (FD's "boosting"): that is where progress usually comes from.
      take_preferred = boost > 0 || !take_preferred;
      if (boost > 0) --boost;
      Open& queue = (take_preferred && !preferred.empty()) || open.empty() ? preferred : open;
      const std::uint32_t id = std::get<2>(queue.top());
      queue.pop();
      if (!expanded.insert(id).second) continue;
      const State s = registry_.get(id);
      if (holds(task_.goal, s)) return solved(id);
      ++result_.stats.expanded;
      const auto mine = helpful_of.find(id);
      if (mine != helpful_of.end()) {
        for (std::size_t o : mine->second) is_helpful[o] = 1;
      }
      applicable(s, ops);
      for (std::size_t o : ops) {
        ++result_.stats.generated;
        State next = apply(task_.operators[o], s);
        const auto [next_id, fresh] = registry_.insert(next, id, o);
        (void)fresh;  // a state first met by EHC keeps its EHC parent: still a valid path
        if (!seen.insert(next_id).second) continue;
        const int hn = evaluate(next, &helpful);
        if (hn == kInfinity) continue;
        if (hn < best_h) {
          best_h = hn;
          boost += 1000;
        }
        helpful_of[next_id] = helpful;
        open.emplace(hn, order, next_id);
        if (is_helpful[o]) preferred.emplace(hn, order, next_id);
        ++order;
      }
      if (mine != helpful_of.end()) {
        for (std::size_t o : mine->second) is_helpful[o] = 0;
        helpful_of.erase(mine);
      }
    }
    unsolvable("the search exhausted every reachable state");
  }

  /// Lazy variant: successors enter the open lists with their parent's h and are
  /// evaluated when popped (far fewer evaluations when the branching factor is high).
  void lazyGreedyBestFirst(std::uint32_t start, int h_start) {
    struct Item {
      int h;
      std::uint64_t order;
      std::uint32_t parent;
      std::size_t op;
      bool operator>(const Item& o) const { return std::tie(h, order) > std::tie(o.h, o.order); }
    };
    using Open = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;
    Open open;
    Open preferred;
    std::uint64_t order = 0;
    std::unordered_set<std::uint32_t> closed;
    std::vector<std::size_t> helpful;
    std::vector<std::size_t> ops;
    std::vector<char> is_helpful(task_.operators.size(), 0);
    bool take_preferred = false;
    int best_h = h_start;
    int boost = 0;
    open.push(Item{h_start, order++, kNoParent, kNoOp});
    while (!open.empty() || !preferred.empty()) {
      if (timedOut()) return;
      take_preferred = boost > 0 || !take_preferred;
      if (boost > 0) --boost;
      Open& queue = (take_preferred && !preferred.empty()) || open.empty() ? preferred : open;
      const Item item = queue.top();
      queue.pop();
      std::uint32_t id = start;
      State s;
      if (item.parent != kNoParent) {
        const State parent = registry_.get(item.parent);
        ++result_.stats.generated;
        s = apply(task_.operators[item.op], parent);
        id = registry_.insert(s, item.parent, item.op).first;
      } else {
        s = registry_.get(start);
      }
      if (!closed.insert(id).second) continue;
      if (holds(task_.goal, s)) return solved(id);
      const int h = evaluate(s, &helpful);
      if (h == kInfinity) continue;
      if (h < best_h) {
        best_h = h;
        boost += 1000;
      }
      ++result_.stats.expanded;
      for (std::size_t o : helpful) is_helpful[o] = 1;
      applicable(s, ops);
      for (std::size_t o : ops) {
        open.push(Item{h, order, id, o});
        if (is_helpful[o]) preferred.push(Item{h, order, id, o});
        ++order;
      }
      for (std::size_t o : helpful) is_helpful[o] = 0;
    }
    unsolvable("the search exhausted every reachable state");
  }

  const GroundTask& task_;
  FfOptions options_;
  Deadline deadline_;
  TaskPlanResult& result_;
  RelaxedPlanGraph rpg_;
  StateRegistry registry_;
  std::vector<std::vector<std::size_t>> by_atom_;
  std::vector<std::size_t> no_pre_;
  std::uint64_t ticks_ = 0;
  bool fallback_ = false;  ///< in the best-first search (which may use another heuristic)
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TaskPlanResult ffSearch(const GroundTask& task, const FfOptions& options, Deadline deadline) {
  const auto start = std::chrono::steady_clock::now();
  TaskPlanResult result;
  FfSearch(task, options, deadline, result).run();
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
    FfSearch(ground_task, options, deadline, result).run();
  }
  result.stats.time_s = secondsSince(start);
  return result;
}

}  // namespace refinery::pddl
