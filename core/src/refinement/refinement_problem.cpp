#include "refinery/refinement/refinement_problem.h"

#include <exception>

#include "refinery/error.h"

namespace refinery {

RefinementObserver::~RefinementObserver() = default;
RefinementProblem::~RefinementProblem() = default;

bool RefinementProblem::sample(int param, Rng& rng) {
  ParameterValue value;
  try {
    value = draw(param, rng);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError("sampler for '" + parameters()[param].type + "' failed: " + e.what());
  }
  return keep(param, std::move(value));
}

bool RefinementProblem::assign(int param, const ParameterValue& value) {
  return keep(param, value);
}

bool RefinementProblem::keep(int param, ParameterValue value) {
  PlanParameter& p = parameters()[param];
  if (value.values.size() != p.bounds.lower.size()) {
    throw PluginError("sampler for '" + p.type + "' returned a value of dimension " +
                      std::to_string(value.values.size()) + " for " + p.name + ", expected " +
                      std::to_string(p.bounds.lower.size()));
  }
  // A small tolerance: bounds computed in one frame and values in another may differ in
  // the last bits.
  constexpr double kTolerance = 1e-9;
  if (const int i = p.bounds.firstOutside(value.values, kTolerance); i >= 0) {
    throw PluginError("sampler for '" + p.type + "' returned a value outside the bounds of " +
                      p.name + ": component " + std::to_string(i) + " is " +
                      std::to_string(value.values[i]) + ", bounds [" +
                      std::to_string(p.bounds.lower[i]) + ", " + std::to_string(p.bounds.upper[i]) +
                      "]");
  }
  ++stats_.samples;
  p.value = std::move(value);
  p.assigned = true;
  ++stats_.ik_calls;
  const bool ok = feasible(param);
  if (!ok) ++stats_.ik_failures;
  if (observer_ != nullptr) observer_->onSample(param, ok);
  return ok;
}

StepOutcome RefinementProblem::motionPlan(std::size_t op) {
  StepPlanning planned = planStep(op);
  if (planned.reused) return std::move(planned.outcome);
  if (planned.planner_calls > 0) {
    stats_.mp_calls += static_cast<std::size_t>(planned.planner_calls);
    stats_.mp_time_s += planned.planner_time_s;
  }
  stats_.straight_checks += planned.straight_checks;
  stats_.collision_checks += planned.collision_checks;
  if (planned.outcome.kind == StepOutcome::Kind::MotionFailure) ++stats_.mp_failures;
  if (planned.outcome.kind == StepOutcome::Kind::PreconditionViolation)
    ++stats_.precondition_violations;
  if (observer_ != nullptr) {
    if (planned.planner_calls > 0) observer_->onMotion(op, planned.outcome);
    observer_->onStep(op, planned.outcome);
  }
  return std::move(planned.outcome);
}

void RefinementStats::add(const RefinementStats& other) {
  iterations += other.iterations;
  resamples += other.resamples;
  samples += other.samples;
  ik_calls += other.ik_calls;
  ik_failures += other.ik_failures;
  mp_calls += other.mp_calls;
  mp_time_s += other.mp_time_s;
  mp_failures += other.mp_failures;
  precondition_violations += other.precondition_violations;
  straight_checks += other.straight_checks;
  collision_checks += other.collision_checks;
}

}  // namespace refinery
