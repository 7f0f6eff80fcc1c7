#include "refinery/learning/rule_fit.h"

namespace refinery {

std::vector<std::size_t> defaultPatiences() {
  return {1, 2, 3, 5, 8, 13, 21, 34, 55, 89};
}

std::optional<double> callsPerSolution(const std::vector<RefinementTrace>& traces,
                                       std::size_t patience) {
  double calls = 0.0;
  std::size_t solved = 0;
  for (const RefinementTrace& trace : traces) {
    if (trace.iterations.empty()) continue;
    const RefinementIteration* end = &trace.iterations.back();
    bool returned = false;
    if (patience > 0) {
      for (const RefinementIteration& it : trace.iterations) {
        // As the refiner: only a failing iteration returns.
        if (it.failed_op < trace.operators && it.stalled >= patience) {
          end = &it;
          returned = true;
          break;
        }
      }
    }
    calls += static_cast<double>(end->mp_calls);
    if (!returned && trace.solved) ++solved;
  }
  if (solved == 0) return std::nullopt;
  return calls / static_cast<double>(solved);
}

RefinementRules fitRefinementRules(const std::vector<RefinementTrace>& traces,
                                   const std::vector<std::size_t>& patiences) {
  RefinementRules rules;
  rules.refinements = static_cast<int>(traces.size());
  const std::optional<double> fixed = callsPerSolution(traces, 0);
  if (fixed) rules.patience_costs[0] = *fixed;
  std::optional<double> best = fixed;
  // Longest first, so that a tie keeps the rule closest to the fixed limit.
  for (auto k_it = patiences.rbegin(); k_it != patiences.rend(); ++k_it) {
    const std::size_t k = *k_it;
    const std::optional<double> cost = callsPerSolution(traces, k);
    if (!cost) continue;
    rules.patience_costs[k] = *cost;
    // Strictly cheaper: on a tie the fixed limit (or the longer patience) stays.
    if (!best || *cost < *best) {
      best = cost;
      rules.stall_patience = k;
    }
  }
  for (const RefinementTrace& trace : traces) {
    for (std::size_t i = 0; i + 1 < trace.iterations.size(); ++i) {
      const RefinementIteration& it = trace.iterations[i];
      if (it.resampled < 0) continue;
      ResampleTally& tally = rules.resample[it.resample_class];
      ++tally.tries;
      if (trace.iterations[i + 1].failed_op > it.failed_op) ++tally.resolved;
    }
  }
  return rules;
}

}  // namespace refinery
