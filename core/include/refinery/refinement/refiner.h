#pragma once
/// @file
/// The two refiners: randomized refinement (Chitnis et al. 2016, Algorithm 1) and backtracking
/// refinement (TRYREFINE of Srivastava et al. 2014).

#include <cstddef>
#include <optional>
#include <string>

#include "refinery/deadline.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/rng.h"

namespace refinery {

struct RefinementFailure {
  std::size_t op = 0;   ///< the failing operator
  StepOutcome outcome;  ///< how it failed
};

struct RefinementResult {
  bool solved = false;
  enum class Status { Solved, IterationLimit, Timeout, Infeasible } status = Status::Infeasible;
  std::optional<RefinementFailure> last_failure;  ///< raised to the task planner as facts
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
};

/// Algorithm 1. Initialises every parameter with an IK-feasible value; motion plans the
/// operators in order; on a motion-planning failure resamples a random parameter of the
/// failing operator, on a precondition violation a random parameter of the violated
/// predicate; stops at success or after max_iterations.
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
