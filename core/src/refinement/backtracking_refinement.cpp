// Backtracking refinement: TRYREFINE of Srivastava et al. 2014, an exhaustive depth-first
// search over the discrete values that the (hand-coded) samplers enumerate.
#include <map>
#include <set>

#include "refinery/refinement/refiner.h"

namespace refinery {

namespace {

class Backtracker {
 public:
  Backtracker(RefinementProblem& problem, const BacktrackingSettings& settings, Deadline deadline)
      : problem_(problem), settings_(settings), deadline_(deadline) {
    // Each parameter is bound by the first operator that uses it.
    std::set<int> bound;
    const auto& params = problem_.parameters();
    new_params_.resize(problem_.operatorCount());
    for (std::size_t op = 0; op < problem_.operatorCount(); ++op) {
      for (int p : problem_.operatorParameters(op)) {
        if (!params[p].fixed && bound.insert(p).second) new_params_[op].push_back(p);
      }
    }
  }

  RefinementResult run() {
    for (const auto& list : new_params_) {
      for (int p : list) {
        if (!problem_.canEnumerate(p)) {
          result_.status = RefinementResult::Status::Infeasible;
          result_.message =
              "backtracking refinement needs samplers that enumerate their values; the "
              "sampler of parameter '" +
              problem_.parameters()[p].name + "' (type " + problem_.parameters()[p].type +
              ") cannot";
          return result_;
        }
        values_[p] = problem_.enumerate(p);
      }
    }
    if (search(0)) {
      result_.solved = true;
      result_.status = RefinementResult::Status::Solved;
    } else if (result_.status == RefinementResult::Status::Infeasible && result_.message.empty()) {
      result_.message = "every combination of the enumerated values failed";
    }
    return result_;
  }

 private:
  bool stop() {
    if (deadline_.expired()) {
      result_.status = RefinementResult::Status::Timeout;
      result_.message = "the deadline passed during refinement";
      return true;
    }
    if (attempts_ >= settings_.max_iterations) {
      result_.status = RefinementResult::Status::IterationLimit;
      result_.message = "no valid refinement within " + std::to_string(settings_.max_iterations) +
                        " motion-planning attempts";
      return true;
    }
    return false;
  }

  // Binds the k-th new parameter of `op`, then motion plans `op` and goes deeper.
  bool bind(std::size_t op, std::size_t k) {
    const auto& list = new_params_[op];
    if (k == list.size()) return tryOperator(op);
    const int p = list[k];
    for (const auto& value : values_[p]) {
      if (halted_) return false;
      if (!problem_.assign(p, value)) continue;  // IK-infeasible: not worth a motion plan
      if (bind(op, k + 1)) return true;
    }
    return false;
  }

  bool tryOperator(std::size_t op) {
    if (stop()) {
      halted_ = true;
      return false;
    }
    ++attempts_;
    ++problem_.stats().iterations;
    StepOutcome outcome = problem_.motionPlan(op);
    if (!outcome.ok()) {
      result_.last_failure = RefinementFailure{op, std::move(outcome)};
      return false;
    }
    return search(op + 1);
  }

  bool search(std::size_t op) {
    if (op == problem_.operatorCount()) return true;
    return bind(op, 0);
  }

  RefinementProblem& problem_;
  BacktrackingSettings settings_;
  Deadline deadline_;
  std::vector<std::vector<int>> new_params_;
  std::map<int, std::vector<ParameterValue>> values_;
  RefinementResult result_;
  std::size_t attempts_ = 0;
  bool halted_ = false;
};

}  // namespace

RefinementResult refineBacktracking(RefinementProblem& problem,
                                    const BacktrackingSettings& settings, Deadline deadline) {
  if (problem.observer() != nullptr) problem.observer()->onStart(problem);
  return Backtracker(problem, settings, deadline).run();
}

}  // namespace refinery
