// What the features need of a SampleContext: the target, the obstructions where they are
// now, and the plan's partner poses. Computed once per sample() call.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "features/feature.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/scene.h"

namespace refinery::learned {

namespace {

/// "(grasp left can1 gp_can1_left bp_start)" -> {grasp, left, can1, gp_can1_left, bp_start}.
std::vector<std::string> tokens(const std::string& op) {
  std::string text = op;
  std::replace(text.begin(), text.end(), '(', ' ');
  std::replace(text.begin(), text.end(), ')', ' ');
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

const PlanParameter* parameterNamed(const std::vector<PlanParameter>& params,
                                    const std::string& name) {
  for (const auto& p : params) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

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

/// Reads the operators that use this parameter: the subject object, the partner pose and
/// the base pose. Operator forms (examples/domains/pick_place.pddl):
///   (grasp ARM OBJ GRASP BASE)   (putdown ARM OBJ PUTDOWN REGION BASE)
void readPlan(const SampleContext& context, FeatureContext& out) {
  if (context.operators == nullptr) return;
  std::vector<std::vector<std::string>> ops;
  for (const auto& op : *context.operators) ops.push_back(tokens(op));
  // A base pose is about the object its grasp or putdown moves.
  for (const auto& t : ops) {
    if ((t.size() == 5 && t[0] == "grasp" && t[4] == context.parameter) ||
        (t.size() == 6 && t[0] == "putdown" && t[5] == context.parameter)) {
      out.subject = t[2];
      break;
    }
  }
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const auto& t = ops[i];
    const bool grasp = t.size() == 5 && t[0] == "grasp" && t[3] == context.parameter;
    const bool putdown = t.size() == 6 && t[0] == "putdown" && t[3] == context.parameter;
    if (!grasp && !putdown) continue;
    out.subject = t[2];
    if (context.parameters == nullptr) return;
    const auto& params = *context.parameters;
    if (const PlanParameter* base = parameterNamed(params, t[grasp ? 4 : 5])) {
      if (base->assigned && base->value.values.size() >= 2) {
        out.base_position =
            base->frame * Eigen::Vector3d(base->value.values[0], base->value.values[1], 0.0);
      }
    }
    // The partner: the next putdown of the same object by the same arm after a grasp, the
    // last grasp of it before a putdown.
    const std::string& arm = t[1];
    const std::string& object = t[2];
    std::optional<std::string> partner;
    if (grasp) {
      for (std::size_t j = i + 1; j < ops.size() && !partner; ++j) {
        if (ops[j].size() == 6 && ops[j][0] == "putdown" && ops[j][1] == arm && ops[j][2] == object)
          partner = ops[j][3];
      }
    } else {
      for (std::size_t j = i; j-- > 0 && !partner;) {
        if (ops[j].size() == 5 && ops[j][0] == "grasp" && ops[j][1] == arm && ops[j][2] == object)
          partner = ops[j][3];
      }
    }
    if (partner) {
      if (const PlanParameter* p = parameterNamed(params, *partner))
        out.partner_approach = approachOf(*p);
    }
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
