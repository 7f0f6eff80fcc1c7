#pragma once
/// @file
/// The two refiners: randomized refinement (Chitnis et al. 2016, Algorithm 1) and backtracking
/// refinement (TRYREFINE of Srivastava et al. 2014).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "refinery/deadline.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/refinement/refinement_rules.h"
#include "refinery/rng.h"

namespace refinery {

struct RefinementFailure {
  std::size_t op = 0;   ///< the failing operator
  StepOutcome outcome;  ///< how it failed
};

/// One iteration of randomized refinement as the rules' fit sees it (learning/rule_fit.h).
struct RefinementIteration {
  std::size_t failed_op = 0;   ///< the first failing step; operatorCount() when none failed
  std::size_t stalled = 0;     ///< iterations since the furthest step reached last grew
  std::size_t mp_calls = 0;    ///< the refinement's MP calls after this iteration's planning
  int resampled = -1;          ///< the parameter resampled after it (-1: none)
  std::string resample_class;  ///< resampleClass() of `resampled` ("" when none)
};

struct RefinementResult {
  bool solved = false;
  enum class Status { Solved, IterationLimit, Timeout, Infeasible } status = Status::Infeasible;
  std::optional<RefinementFailure> last_failure;  ///< raised to the task planner as facts
  /// With raise_most_frequent: the news that came most often in this refinement (what to
  /// raise instead of last_failure's), or "" when none came.
  std::string most_frequent_news;
  /// Returned by the learned return rule (return_after_stall), not at the fixed limit.
  bool stalled = false;
  std::string message;
};

const char* toString(RefinementResult::Status status);

struct RandomizedRefinementSettings {
  std::size_t max_iterations = 100;        ///< N of Algorithm 1
  std::size_t max_feasibility_tries = 50;  ///< samples per (re)sample until an IK-feasible one
  /// Training (Chitnis et al. 2016, Sec. V-B): after a valid refinement, resample one parameter at
  /// random and go on until the resample budget is spent (never stops at success).
  bool continue_after_success = false;
  std::size_t max_resamples = 0;  ///< with continue_after_success: L; 0 = unbounded
  /// Returns to the task planner before max_iterations (not in the paper, whose limit is
  /// fixed): when `news` has named the same thing for `return_after_repeats` failures of
  /// this refinement, that failure is the one raised. 0 (or no `news`): Algorithm 1's
  /// fixed limit only. `news` says what a failure would tell the task planner that it does
  /// not know yet (e.g. its new failure facts, joined), or "" when nothing.
  std::size_t return_after_repeats = 0;
  /// At the iteration limit, name the news that came most often (most_frequent_news; ties:
  /// the one that reached that count last), not only the last failure.
  bool raise_most_frequent = false;
  std::function<std::string(const RefinementFailure&)> news = nullptr;
  /// The learned return rule (refinement_rules.h): return to the task planner once the
  /// furthest step reached has not grown for this many iterations; 0: off.
  std::size_t return_after_stall = 0;
  /// The learned resample rule: with rules, a failure's parameter to resample is drawn by
  /// chooseResample(); null: uniformly, as Algorithm 1.
  const RefinementRules* resample_rules = nullptr;
  /// Told every iteration (fitting the rules); null: nothing is recorded.
  std::function<void(const RefinementIteration&)> on_iteration = nullptr;
};

/// Algorithm 1. Initialises every parameter with an IK-feasible value; motion plans the
/// operators in order; on a motion-planning failure resamples a random parameter of the
/// failing operator, on a precondition violation a random parameter of the violated
/// predicate (or one chosen by resample_rules); stops at success, after max_iterations,
/// when the same news repeats (return_after_repeats), or when progress stalls
/// (return_after_stall).
RefinementResult refineRandomized(RefinementProblem& problem,
                                  const RandomizedRefinementSettings& settings, Rng& rng,
                                  Deadline deadline);

struct BacktrackingSettings {
  std::size_t max_iterations = 100;  ///< operator motion-planning attempts in all
};

/// TRYREFINE: exhaustive depth-first search over the discrete values each parameter's
/// sampler enumerates, binding parameters in the order the operators first use them.
RefinementResult refineBacktracking(RefinementProblem& problem,
                                    const BacktrackingSettings& settings, Deadline deadline);

}  // namespace refinery
