#include "pictures/replay/sample_recorder.h"

#include "refinery/plan_steps.h"

namespace refinery::app {

Eigen::Vector3d worldPointOf(const PlanParameter& parameter, const Eigen::VectorXd& values) {
  const Eigen::Index n = values.size();
  if (parameter.role == roles::kBase) {
    // (x, y, theta): fixed ones are world values, sampled ones lie in the frame.
    const Eigen::Vector3d local(n > 0 ? values[0] : 0.0, n > 1 ? values[1] : 0.0, 0.0);
    Eigen::Vector3d world = parameter.fixed ? local : Eigen::Vector3d(parameter.frame * local);
    world.z() = 0.0;
    return world;
  }
  const Eigen::Vector3d local(n > 0 ? values[0] : 0.0, n > 1 ? values[1] : 0.0,
                              n > 2 ? values[2] : 0.0);
  return parameter.frame * local;
}

void SampleRecorder::onStart(const RefinementProblem& problem) {
  problem_ = &problem;
  ++plan_;
  pending_.assign(problem.parameters().size(), Eigen::VectorXd());
  has_pending_.assign(problem.parameters().size(), false);
  last_failure_.clear();
}

void SampleRecorder::onSample(int param, bool ik_feasible) {
  if (problem_ == nullptr || param < 0 || static_cast<std::size_t>(param) >= pending_.size())
    return;
  if (has_pending_[param]) {
    reject(param, pending_[param], last_failure_.empty() ? "replaced" : last_failure_);
    has_pending_[param] = false;
  }
  const Eigen::VectorXd& value = problem_->parameters()[param].value.values;
  if (!ik_feasible) {
    reject(param, value, "ik");
    return;
  }
  pending_[param] = value;
  has_pending_[param] = true;
  last_failure_.clear();
}

void SampleRecorder::onMotion(std::size_t /*op*/, const StepOutcome& outcome) {
  if (outcome.ok()) return;
  if (!outcome.collisions.contacts.empty()) {
    last_failure_ = "collision";
  } else {
    last_failure_ = outcome.kind == StepOutcome::Kind::MotionFailure ? "motion" : "precondition";
  }
}

void SampleRecorder::reject(int param, const Eigen::VectorXd& values, const std::string& reason) {
  const PlanParameter& p = problem_->parameters()[param];
  RecordedSample sample;
  sample.name = p.name;
  sample.type = p.type;
  sample.role = p.role;
  sample.position = worldPointOf(p, values);
  sample.reason = reason;
  sample.plan = plan_;
  rejected_.push_back(std::move(sample));
}

}  // namespace refinery::app
