// The complete fallback: greedy best-first search on h_FF with a preferred open list for
// helpful actions, eager or lazy (see search_context.h).
#include <functional>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "ff_task/search_context.h"

namespace refinery::pddl::ff_detail {

/// Greedy best-first search on h_FF over all applicable operators; complete on the
/// finite state space (duplicates are not reopened). Successors reached by helpful
/// actions also enter a second, preferred open list, and the two are popped in turn
/// (a search order, not a pruning: every successor is in the main list).
void greedyBestFirst(SearchContext& context, std::uint32_t start, int h_start) {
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
  context.evaluate(context.registry.get(start), &helpful);
  helpful_of[start] = helpful;
  open.emplace(h_start, order++, start);
  std::vector<std::size_t> ops;
  std::vector<char> is_helpful(context.task.operators.size(), 0);
  bool take_preferred = false;
  int best_h = h_start;
  int boost = 0;
  while (!open.empty() || !preferred.empty()) {
    if (context.timedOut()) return;
    // Alternate, and favour the preferred list for a while after each new best h
    // (FD's "boosting"): that is where progress usually comes from.
    take_preferred = boost > 0 || !take_preferred;
    if (boost > 0) --boost;
    Open& queue = (take_preferred && !preferred.empty()) || open.empty() ? preferred : open;
    const std::uint32_t id = std::get<2>(queue.top());
    queue.pop();
    if (!expanded.insert(id).second) continue;
    const State s = context.registry.get(id);
    if (holds(context.task.goal, s)) return context.solved(id);
    ++context.result.stats.expanded;
    const auto mine = helpful_of.find(id);
    if (mine != helpful_of.end()) {
      for (std::size_t o : mine->second) is_helpful[o] = 1;
    }
    context.applicable(s, ops);
    for (std::size_t o : ops) {
      ++context.result.stats.generated;
      State next = apply(context.task.operators[o], s);
      const auto [next_id, fresh] = context.registry.insert(next, id, o);
      (void)fresh;  // a state first met by EHC keeps its EHC parent: still a valid path
      if (!seen.insert(next_id).second) continue;
      const int hn = context.evaluate(next, &helpful);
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
  context.unsolvable("the search exhausted every reachable state");
}

/// Lazy variant: successors enter the open lists with their parent's h and are
/// evaluated when popped (far fewer evaluations when the branching factor is high).
void lazyGreedyBestFirst(SearchContext& context, std::uint32_t start, int h_start) {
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
  std::vector<char> is_helpful(context.task.operators.size(), 0);
  bool take_preferred = false;
  int best_h = h_start;
  int boost = 0;
  open.push(Item{h_start, order++, kNoParent, kNoOp});
  while (!open.empty() || !preferred.empty()) {
    if (context.timedOut()) return;
    take_preferred = boost > 0 || !take_preferred;
    if (boost > 0) --boost;
    Open& queue = (take_preferred && !preferred.empty()) || open.empty() ? preferred : open;
    const Item item = queue.top();
    queue.pop();
    std::uint32_t id = start;
    State s;
    if (item.parent != kNoParent) {
      const State parent = context.registry.get(item.parent);
      ++context.result.stats.generated;
      s = apply(context.task.operators[item.op], parent);
      id = context.registry.insert(s, item.parent, item.op).first;
    } else {
      s = context.registry.get(start);
    }
    if (!closed.insert(id).second) continue;
    if (holds(context.task.goal, s)) return context.solved(id);
    const int h = context.evaluate(s, &helpful);
    if (h == kInfinity) continue;
    if (h < best_h) {
      best_h = h;
      boost += 1000;
    }
    ++context.result.stats.expanded;
    for (std::size_t o : helpful) is_helpful[o] = 1;
    context.applicable(s, ops);
    for (std::size_t o : ops) {
      open.push(Item{h, order, id, o});
      if (is_helpful[o]) preferred.push(Item{h, order, id, o});
      ++order;
    }
    for (std::size_t o : helpful) is_helpful[o] = 0;
  }
  context.unsolvable("the search exhausted every reachable state");
}

}  // namespace refinery::pddl::ff_detail
