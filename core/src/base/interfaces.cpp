// Out-of-line destructors and the small helpers of the plugin interfaces: anchoring the
// vtables in core keeps dynamic_cast and exception matching working across plugins.
#include <algorithm>

#include "refinery/collision_world.h"
#include "refinery/domain.h"
#include "refinery/error.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/robot_state.h"
#include "refinery/task_planner.h"

namespace refinery {

TaskPlanner::~TaskPlanner() = default;
MotionPlanner::~MotionPlanner() = default;
CollisionWorld::~CollisionWorld() = default;

long CollisionWorld::firstCollidingState(RobotState& state, const std::vector<int>& variables,
                                         const Eigen::MatrixXd& values) {
  if (values.rows() != static_cast<Eigen::Index>(variables.size()))
    throw Error("firstCollidingState: " + std::to_string(values.rows()) + " rows for " +
                std::to_string(variables.size()) + " variables");
  for (Eigen::Index column = 0; column < values.cols(); ++column) {
    for (std::size_t i = 0; i < variables.size(); ++i)
      state.setPosition(variables[i], values(static_cast<Eigen::Index>(i), column));
    setRobotState(state);
    if (inCollision()) return static_cast<long>(column);
  }
  return -1;
}
ParameterSampler::~ParameterSampler() = default;
Domain::~Domain() = default;
DomainProblem::~DomainProblem() = default;
BoundPlan::~BoundPlan() = default;
WorldMemo::~WorldMemo() = default;

BoundPlan::BoundPlan(std::map<std::string, ParameterSampler*> samplers)
    : samplers_(std::move(samplers)) {}

ParameterSampler& BoundPlan::samplerOf(int param) const {
  const PlanParameter& p = parameters()[param];
  const auto it = samplers_.find(p.type);
  if (it == samplers_.end() || it->second == nullptr)
    throw Error("no sampler for parameter type '" + p.type + "' (of " + p.name + ")");
  return *it->second;
}

ParameterValue BoundPlan::draw(int param, Rng& rng) {
  return samplerOf(param).sample(sampleContext(param), rng);
}

bool BoundPlan::canEnumerate(int param) const {
  return samplerOf(param).canEnumerate();
}

std::vector<ParameterValue> BoundPlan::enumerate(int param) const {
  return samplerOf(param).enumerate(sampleContext(param));
}
LearnableSampler::~LearnableSampler() = default;

void LearnableSampler::addReference(const SampleContext& context,
                                    const std::vector<Eigen::VectorXd>& /*values*/, Rng& /*rng*/) {
  throw PluginError("the sampler for parameter type '" + context.type +
                    "' cannot be warm-started (its plugin has no addReference)");
}

std::vector<std::string> LearnableSampler::fitReference(double /*l2*/) {
  throw PluginError(
      "a sampler of the config cannot be warm-started (its plugin has no "
      "fitReference)");
}

std::vector<ParameterValue> ParameterSampler::enumerate(const SampleContext& context) const {
  throw PluginError("sampler for parameter type '" + context.type +
                    "' cannot enumerate its values (backtracking refinement needs a sampler "
                    "whose plugin can: canEnumerate() true)");
}

int Bounds::firstOutside(const Eigen::VectorXd& x, double tolerance) const {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lower[i] - tolerance && x[i] <= upper[i] + tolerance)) return static_cast<int>(i);
  }
  return -1;
}

bool Bounds::contains(const Eigen::VectorXd& x, double tolerance) const {
  return x.size() == lower.size() && firstOutside(x, tolerance) < 0;
}

bool CollisionReport::involves(const std::string& body) const {
  return std::any_of(contacts.begin(), contacts.end(),
                     [&](const Contact& c) { return c.body_a == body || c.body_b == body; });
}

std::string PlanStep::toString() const {
  std::string out = "(" + action;
  for (const auto& argument : arguments) out += " " + argument;
  return out + ")";
}

const char* toString(TaskPlanStatus status) {
  switch (status) {
    case TaskPlanStatus::Solved: return "solved";
    case TaskPlanStatus::Unsolvable: return "unsolvable";
    case TaskPlanStatus::Timeout: return "timeout";
    case TaskPlanStatus::Error: return "error";
  }
  return "unknown";
}

const char* toString(MotionStatus status) {
  switch (status) {
    case MotionStatus::Solved: return "solved";
    case MotionStatus::NoSolution: return "no_solution";
    case MotionStatus::Timeout: return "timeout";
    case MotionStatus::InvalidStart: return "invalid_start";
    case MotionStatus::InvalidGoal: return "invalid_goal";
    case MotionStatus::Error: return "error";
  }
  return "unknown";
}

}  // namespace refinery
