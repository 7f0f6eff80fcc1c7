// What the features need of a SampleContext: the target, the obstructions where they are
// now, and the plan's partner poses. Computed once per sample() call.
#include <algorithm>
#include <cmath>

#include "features/feature.h"
#include "refinery/plan_steps.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/scene.h"

namespace refinery::learned {

namespace {

/// Horizontal world direction from a grasp or putdown pre-pose to its target: the value is
/// the pre-pose's offset from the target, so the approach is minus the value.
std::optional<Eigen::Vector2d> approachOf(const PlanParameter& p) {
  if (!p.assigned || p.value.values.size() < 2) return std::nullopt;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  offset.head(std::min<Eigen::Index>(3, p.value.values.size())) =
      p.value.values.head(std::min<Eigen::Index>(3, p.value.values.size()));
  const Eigen::Vector2d approach = -(p.frame.linear() * offset).head<2>();
  if (approach.norm() < 1e-9) return std::nullopt;
  return approach.normalized();
}

/// Reads the plan steps that bind this parameter, by the roles their arguments have
/// (plan_steps.h): the object they move, the base pose they act from, and the partner pose
/// (the place of the same object by the same arm after a grasp, the grasp before a place).
void readPlan(const SampleContext& context, FeatureContext& out) {
  if (context.steps == nullptr) return;
  const std::vector<PlanStepInfo>& steps = *context.steps;
  const int self = context.index;
  auto nameOf = [](const StepArgument* a) { return a == nullptr ? std::string() : a->name; };
  // A base pose is about the object its grasp or place moves.
  for (const auto& step : steps) {
    const StepArgument* base = step.withRole(roles::kBase);
    const StepArgument* object = step.withRole(roles::kObject);
    if (base != nullptr && object != nullptr && base->parameter == self && self >= 0) {
      out.subject = object->name;
      break;
    }
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlanStepInfo& step = steps[i];
    const StepArgument* grasp_arg = step.withRole(roles::kGrasp);
    const StepArgument* place_arg = step.withRole(roles::kPlace);
    const bool grasp = grasp_arg != nullptr && grasp_arg->parameter == self && self >= 0;
    const bool place = place_arg != nullptr && place_arg->parameter == self && self >= 0;
    if (!grasp && !place) continue;
    const std::string object = nameOf(step.withRole(roles::kObject));
    const std::string arm = nameOf(step.withRole(roles::kArm));
    if (!object.empty()) out.subject = object;
    if (context.parameters == nullptr) return;
    const auto& params = *context.parameters;
    if (const StepArgument* base = step.withRole(roles::kBase);
        base != nullptr && base->parameter >= 0) {
      const PlanParameter& b = params[base->parameter];
      if (b.assigned && b.value.values.size() >= 2) {
        out.base_position = b.frame * Eigen::Vector3d(b.value.values[0], b.value.values[1], 0.0);
      }
    }
    // The partner: the next place of the same object by the same arm after a grasp, the
    // last grasp of it before a place.
    auto sameHandling = [&](const PlanStepInfo& other) {
      return nameOf(other.withRole(roles::kObject)) == object &&
             nameOf(other.withRole(roles::kArm)) == arm;
    };
    const StepArgument* partner = nullptr;
    if (grasp) {
      for (std::size_t j = i + 1; j < steps.size() && partner == nullptr; ++j) {
        if (sameHandling(steps[j])) partner = steps[j].withRole(roles::kPlace);
      }
    } else {
      for (std::size_t j = i; j-- > 0 && partner == nullptr;) {
        if (sameHandling(steps[j])) partner = steps[j].withRole(roles::kGrasp);
      }
    }
    if (partner != nullptr && partner->parameter >= 0)
      out.partner_approach = approachOf(params[partner->parameter]);
    return;
  }
}

void readObstructions(const SampleContext& context, FeatureContext& out) {
  const SceneState* state = context.state;
  const Scene* scene =
      context.scene != nullptr ? context.scene : (state != nullptr ? &state->scene() : nullptr);
  if (scene == nullptr) return;
  const auto add = [&](const SceneBody& body, const Eigen::Vector3d& position) {
    out.obstructions.push_back(
        Obstruction{body.name, position, horizontalRadius(body), body.kind == BodyKind::Fixed});
  };
  for (const SceneBody& body : scene->bodies()) {
    if (body.kind != BodyKind::Movable || body.name == context.target || body.name == out.subject)
      continue;
    // The initial pose, unless the state knows better.
    Eigen::Vector3d position = body.pose.translation();
    if (state != nullptr && state->scene().bodyIndex(body.name) >= 0) {
      if (state->attachment(body.name) != nullptr) continue;  // held: not in the way
      position = state->pose(body.name).translation();
    }
    add(body, position);
  }
  for (const SceneBody& body : scene->bodies()) {
    if (body.kind == BodyKind::Fixed && body.name != context.target)
      add(body, body.pose.translation());  // fixed bodies never move
  }
}

}  // namespace

Eigen::Vector3d worldPosition(const Pose& frame, const Eigen::VectorXd& x) {
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  const Eigen::Index n = std::min<Eigen::Index>(3, x.size());
  local.head(n) = x.head(n);
  return frame * local;
}

double horizontalCosine(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na < 1e-9 || nb < 1e-9) return 0.0;
  return std::clamp(a.dot(b) / (na * nb), -1.0, 1.0);
}

FeatureContext makeFeatureContext(const SampleContext& context) {
  FeatureContext out;
  out.sample = &context;
  out.dimension = context.bounds.dimension();
  out.target = context.frame.translation();
  out.subject = context.target;
  readPlan(context, out);
  readObstructions(context, out);
  return out;
}

Feature::~Feature() = default;

}  // namespace refinery::learned
