#pragma once
// A hand-made RefinementProblem with known answers, for the refiners' tests: parameters
// are numbers in [0, 1], feasibility and operator success are simple predicates of their
// values, every planned step is one motion-planner call.
#include <functional>
#include <string>
#include <vector>

#include "refinery/refinement/refinement_problem.h"

namespace refinery {

/// Each parameter has type "t" unless a test renames it.
class FakeProblem : public RefinementProblem {
 public:
  using Predicate = std::function<bool(const std::vector<double>&)>;
  struct Op {
    std::vector<int> params;
    Predicate succeeds;                 // motion planning works
    Predicate preconditions = nullptr;  // else a violation naming `violated`
    std::vector<int> violated;
  };

  explicit FakeProblem(int param_count) {
    for (int i = 0; i < param_count; ++i) {
      PlanParameter p;
      p.name = "p" + std::to_string(i);
      p.type = "t";
      p.bounds.lower = Eigen::VectorXd::Zero(1);
      p.bounds.upper = Eigen::VectorXd::Ones(1);
      params_.push_back(p);
    }
  }

  std::vector<Op> ops;
  std::function<bool(int, double)> is_feasible = [](int, double) { return true; };
  bool enumerable = true;
  std::vector<int> resampled;  // what the refiner chose, in order

  std::size_t operatorCount() const override { return ops.size(); }
  std::string operatorName(std::size_t op) const override {
    return "(op" + std::to_string(op) + ")";
  }
  std::vector<PlanParameter>& parameters() override { return params_; }
  const std::vector<PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t op) const override { return ops[op].params; }

  bool canEnumerate(int) const override { return enumerable; }
  std::vector<ParameterValue> enumerate(int) const override {
    std::vector<ParameterValue> values;
    for (int i = 1; i <= 9; ++i) values.push_back({Eigen::VectorXd::Constant(1, i / 10.0)});
    return values;
  }
  std::vector<double> current() const {
    std::vector<double> v;
    for (const auto& p : params_) v.push_back(p.assigned ? p.value.values[0] : -1.0);
    return v;
  }

 protected:
  ParameterValue draw(int, Rng& rng) override {
    ParameterValue v;
    v.values = Eigen::VectorXd::Constant(1, rng.uniform01());
    return v;
  }
  bool feasible(int param) override { return is_feasible(param, params_[param].value.values[0]); }
  StepPlanning planStep(std::size_t op) override {
    const auto values = current();
    StepPlanning planned;
    planned.planner_calls = 1;
    if (!ops[op].succeeds(values)) {
      planned.outcome.kind = StepOutcome::Kind::MotionFailure;
      planned.outcome.detail = "fake failure";
    } else if (ops[op].preconditions && !ops[op].preconditions(values)) {
      planned.outcome.kind = StepOutcome::Kind::PreconditionViolation;
      planned.outcome.violated_parameters = ops[op].violated;
    }
    return planned;
  }

 private:
  std::vector<PlanParameter> params_;
};

inline FakeProblem::Op makeOp(std::vector<int> params, FakeProblem::Predicate succeeds) {
  FakeProblem::Op op;
  op.params = std::move(params);
  op.succeeds = std::move(succeeds);
  return op;
}

}  // namespace refinery
