// FF's enforced hill-climbing with helpful actions (see search_context.h).
#include <deque>
#include <unordered_set>
#include <utility>

#include "ff_task/search_context.h"

namespace refinery::pddl::ff_detail {

/// FF's EHC: from the current state, breadth-first over helpful successors until a
/// strictly better one. False when a breadth-first search runs dry (or on timeout).
bool enforcedHillClimbing(SearchContext& context, std::uint32_t start, int h_start) {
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
  State state = context.registry.get(current);
  context.evaluate(state, &helpful);
  while (!holds(context.task.goal, state)) {
    seen.clear();
    seen.insert(current);
    queue.clear();
    queue.push_back(Entry{current, helpful});
    bool improved = false;
    std::size_t plateau = 0;
    while (!queue.empty() && !improved) {
      if (context.timedOut()) return false;
      if (context.options.ehc_plateau_limit > 0 && ++plateau > context.options.ehc_plateau_limit)
        return false;
      Entry entry = std::move(queue.front());
      queue.pop_front();
      const State s = context.registry.get(entry.id);
      ++context.result.stats.expanded;
      if (context.options.helpful_actions) {
        ops = entry.helpful;
      } else {
        context.applicable(s, ops);
      }
      for (std::size_t o : ops) {
        if (!holds(context.task.operators[o].precondition, s)) continue;
        ++context.result.stats.generated;
        State next = apply(context.task.operators[o], s);
        const auto [id, fresh] = context.registry.insert(next, entry.id, o);
        (void)fresh;
        if (!seen.insert(id).second) continue;
        const int h = context.evaluate(next, &helpful);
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
  context.solved(current);
  return true;
}

}  // namespace refinery::pddl::ff_detail
