#pragma once
// A RefinementProblem whose hooks return what the test sets: for tests of core's
// bookkeeping and of the observers that watch it.
#include <string>
#include <vector>

#include "refinery/refinement/refinement_problem.h"

namespace refinery::test {

/// One 1-D parameter in [0, 1] and two operators; what its hooks return is set by the test.
class HookProblem final : public RefinementProblem {
 public:
  HookProblem() {
    PlanParameter p;
    p.name = "p0";
    p.type = "t";
    p.bounds.lower = Eigen::VectorXd::Zero(1);
    p.bounds.upper = Eigen::VectorXd::Ones(1);
    params_.push_back(p);
  }
  Eigen::VectorXd next_value = Eigen::VectorXd::Constant(1, 0.5);
  bool is_feasible = true;
  StepPlanning next_step;

  std::size_t operatorCount() const override { return 2; }
  std::string operatorName(std::size_t op) const override {
    return "(op" + std::to_string(op) + ")";
  }
  std::vector<PlanParameter>& parameters() override { return params_; }
  const std::vector<PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t) const override { return {0}; }
  bool canEnumerate(int) const override { return false; }
  std::vector<ParameterValue> enumerate(int) const override { return {}; }

 protected:
  ParameterValue draw(int, Rng&) override { return {next_value}; }
  bool feasible(int) override { return is_feasible; }
  StepPlanning planStep(std::size_t) override { return next_step; }

 private:
  std::vector<PlanParameter> params_;
};

}  // namespace refinery::test
