#pragma once
/// @file
/// Fitting the learned refinement rules (refinement/refinement_rules.h) from refinements
/// run with Algorithm 1's fixed rules: their iterations, as randomized refinement tells
/// them (RandomizedRefinementSettings::on_iteration).
///
/// The fixed rules are the right data for both fits. The uniform pick is an unbiased
/// experiment on every class of resample; and a refinement run to the fixed limit shows
/// what any earlier return would have cost: returning at the first iteration that has
/// stalled `K` times costs the MP calls made until then, and the refinement that follows
/// is taken to cost as a fresh one does (renewal), so the expected MP calls per solution
/// of patience K are (sum of the traces' costs under K) / (traces solved before K stops
/// them). The patience is the cheapest candidate, and only when cheaper than the fixed
/// limit (its cost: all calls / all solved).

#include <cstddef>
#include <optional>
#include <vector>

#include "refinery/refinement/refinement_rules.h"
#include "refinery/refinement/refiner.h"

namespace refinery {

/// One refinement, iteration by iteration.
struct RefinementTrace {
  std::vector<RefinementIteration> iterations;
  std::size_t operators = 0;  ///< steps of its plan (an iteration's failed_op when none failed)
  bool solved = false;
};

/// 1, 2, 3, 5, 8, 13, 21, 34, 55, 89: the patiences a fit tries.
std::vector<std::size_t> defaultPatiences();

/// Expected MP calls per solution when returning at `patience` stalled iterations (0: the
/// fixed limit); empty when no trace would solve.
std::optional<double> callsPerSolution(const std::vector<RefinementTrace>& traces,
                                       std::size_t patience);

/// Both rules from `traces` (refinements run with the fixed rules).
RefinementRules fitRefinementRules(const std::vector<RefinementTrace>& traces,
                                   const std::vector<std::size_t>& patiences = defaultPatiences());

}  // namespace refinery
