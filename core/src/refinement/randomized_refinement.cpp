// Randomized refinement, Chitnis et al. 2016, Algorithm 1.
#include <algorithm>
#include <map>

#include "refinery/refinement/refiner.h"

namespace refinery {

const char* toString(RefinementResult::Status status) {
  switch (status) {
    case RefinementResult::Status::Solved: return "solved";
    case RefinementResult::Status::IterationLimit: return "iteration_limit";
    case RefinementResult::Status::Timeout: return "timeout";
    case RefinementResult::Status::Infeasible: return "infeasible";
  }
  return "unknown";
}

namespace {

/// Draws values for `param` until one is IK-feasible (Section IV: only IK-feasible values
/// are handed to the motion planner). Returns false when none was found in `tries`.
bool sampleUntilFeasible(RefinementProblem& problem, int param, std::size_t tries, Rng& rng,
                         Deadline deadline) {
  for (std::size_t t = 0; t < tries; ++t) {
    if (problem.sample(param, rng)) return true;
    if (deadline.expired()) return false;
  }
  return false;
}

std::vector<int> resampleCandidates(const RefinementProblem& problem,
                                    const RefinementFailure& failure) {
  const auto& params = problem.parameters();
  std::vector<int> candidates;
  const bool precondition = failure.outcome.kind == StepOutcome::Kind::PreconditionViolation;
  const std::vector<int> named =
      precondition ? failure.outcome.violated_parameters : problem.operatorParameters(failure.op);
  for (int p : named) {
    if (p >= 0 && static_cast<std::size_t>(p) < params.size() && !params[p].fixed)
      candidates.push_back(p);
  }
  // A violated predicate that names only fixed parameters still has an operator to blame.
  if (candidates.empty() && precondition) {
    for (int p : problem.operatorParameters(failure.op)) {
      if (!params[p].fixed) candidates.push_back(p);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  return candidates;
}

}  // namespace

RefinementResult refineRandomized(RefinementProblem& problem,
                                  const RandomizedRefinementSettings& settings, Rng& rng,
                                  Deadline deadline) {
  RefinementResult result;
  auto& params = problem.parameters();
  RefinementStats& stats = problem.stats();
  if (problem.observer() != nullptr) problem.observer()->onStart(problem);

  // Line 2: every parameter starts with an IK-feasible value (where one can be found).
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (!params[p].fixed)
      sampleUntilFeasible(problem, static_cast<int>(p), settings.max_feasibility_tries, rng,
                          deadline);
  }

  const std::size_t n = problem.operatorCount();
  // How often each piece of news came in this refinement (return_after_repeats).
  std::map<std::string, std::size_t> news_count;
  const bool counts_news =
      (settings.return_after_repeats > 0 || settings.raise_most_frequent) && settings.news;
  std::size_t most_count = 0;
  // Progress for the return rule: the furthest step any iteration reached, and since when.
  std::size_t furthest = 0;
  std::size_t stalled = 0;
  RefinementIteration record;
  auto tell = [&](int resampled, const std::optional<RefinementFailure>& failure) {
    if (!settings.on_iteration) return;
    record.resampled = resampled;
    record.resample_class =
        resampled >= 0 && failure ? resampleClass(problem, *failure, resampled) : std::string();
    settings.on_iteration(record);
  };
  for (std::size_t iteration = 0; iteration < settings.max_iterations; ++iteration) {
    if (deadline.expired()) {
      result.status = RefinementResult::Status::Timeout;
      result.message = "the deadline passed during refinement";
      return result;
    }
    ++stats.iterations;
    std::optional<RefinementFailure> failure;
    for (std::size_t op = 0; op < n && !failure; ++op) {
      StepOutcome outcome = problem.motionPlan(op);
      if (!outcome.ok()) failure = RefinementFailure{op, std::move(outcome)};
    }
    const std::size_t reached = failure ? failure->op : n;
    if (iteration == 0 || reached > furthest) {
      furthest = reached;
      stalled = 0;
    } else {
      ++stalled;
    }
    record.failed_op = reached;
    record.stalled = stalled;
    record.mp_calls = stats.mp_calls;

    std::vector<int> candidates;
    if (!failure) {
      result.solved = true;
      result.status = RefinementResult::Status::Solved;
      if (!settings.continue_after_success) {
        tell(-1, failure);
        return result;
      }
      // Training: forcibly resample one parameter at random and go on (Section V-B).
      for (std::size_t p = 0; p < params.size(); ++p) {
        if (!params[p].fixed) candidates.push_back(static_cast<int>(p));
      }
      if (candidates.empty()) return result;
    } else {
      result.solved = false;
      result.last_failure = failure;
      if (counts_news) {
        const std::string news = settings.news(*failure);
        const std::size_t count = news.empty() ? 0 : ++news_count[news];
        if (settings.raise_most_frequent && count > 0 && count >= most_count) {
          most_count = count;
          result.most_frequent_news = news;
        }
        if (count > 0 && settings.return_after_repeats > 0 &&
            count >= settings.return_after_repeats) {
          result.status = RefinementResult::Status::IterationLimit;
          result.message = "the same failure came " +
                           std::to_string(settings.return_after_repeats) +
                           " times: returned to the task planner";
          tell(-1, failure);
          return result;
        }
      }
      if (settings.return_after_stall > 0 && stalled >= settings.return_after_stall &&
          furthest < n) {
        result.status = RefinementResult::Status::IterationLimit;
        result.stalled = true;
        result.message = "no iteration got past " + problem.operatorName(furthest) + " in " +
                         std::to_string(stalled) + " iterations: returned to the task planner";
        tell(-1, failure);
        return result;
      }
      candidates = resampleCandidates(problem, *failure);
      if (candidates.empty()) {
        result.status = RefinementResult::Status::Infeasible;
        result.message = "operator " + problem.operatorName(failure->op) +
                         " failed and has no parameter to resample: " + failure->outcome.detail;
        tell(-1, failure);
        return result;
      }
    }

    if (settings.continue_after_success && settings.max_resamples > 0 &&
        stats.resamples >= settings.max_resamples) {
      tell(-1, failure);
      break;
    }
    const int chosen =
        settings.resample_rules != nullptr && failure
            ? chooseResample(*settings.resample_rules, problem, *failure, candidates, rng)
            : candidates[rng.index(candidates.size())];
    tell(chosen, failure);
    if (problem.observer() != nullptr) problem.observer()->onResample(chosen);
    ++stats.resamples;
    sampleUntilFeasible(problem, chosen, settings.max_feasibility_tries, rng, deadline);
  }
  if (!result.solved) {
    result.status = RefinementResult::Status::IterationLimit;
    result.message =
        "no valid refinement within " + std::to_string(settings.max_iterations) + " iterations";
  }
  return result;
}

}  // namespace refinery
