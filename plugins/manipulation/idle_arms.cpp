#include "manipulation/idle_arms.h"

#include <algorithm>

#include "manipulation/operator_support.h"
#include "manipulation/world_sync.h"

namespace refinery::detail {

namespace {

/// The arm whose joints move `link` (its chain's links, hand and fingers), or null.
const ArmInfo* armMoving(const std::string& link, const RobotModel& model,
                         const std::vector<ArmInfo>& arms) {
  int index = model.linkIndex(link);
  while (index >= 0) {
    const int joint = model.links()[index].parent_joint;
    if (joint < 0) return nullptr;
    const int variable = model.joints()[joint].first_variable;
    for (const ArmInfo& arm : arms) {
      const auto& vars = model.group(arm.group).variables;
      if (variable >= 0 && std::find(vars.begin(), vars.end(), variable) != vars.end()) return &arm;
    }
    index = model.joints()[joint].parent_link;
  }
  return nullptr;
}

/// The arm a contact's body belongs to: a link it moves, or an object its hand holds.
const ArmInfo* armOf(const std::string& body, const GeometricState& state,
                     const std::vector<ArmInfo>& arms) {
  const RobotModel& model = state.robot.model();
  if (model.linkIndex(body) >= 0) return armMoving(body, model, arms);
  if (const auto* held = state.scene.attachment(body)) return armMoving(held->link, model, arms);
  return nullptr;
}

void addCounts(OperatorResult& to, const OperatorResult& from) {
  to.planner_calls += from.planner_calls;
  to.planner_time_s += from.planner_time_s;
  to.straight_checks += from.straight_checks;
  to.collision_checks += from.collision_checks;
}

}  // namespace

std::vector<const ArmInfo*> idleArmsInTheWay(const CollisionReport& report, const ArmInfo* working,
                                             const GeometricState& state,
                                             const std::vector<ArmInfo>& arms) {
  std::vector<const ArmInfo*> idle;
  auto add = [&](const ArmInfo* arm) {
    if (arm != nullptr && std::find(idle.begin(), idle.end(), arm) == idle.end())
      idle.push_back(arm);
  };
  for (const Contact& contact : report.contacts) {
    const ArmInfo* a = armOf(contact.body_a, state, arms);
    const ArmInfo* b = armOf(contact.body_b, state, arms);
    if (working == nullptr) {
      add(a);
      add(b);
      continue;
    }
    if (a == nullptr || b == nullptr || a == b) continue;
    if (a->name != working->name && b->name != working->name) continue;
    add(a->name == working->name ? b : a);
  }
  return idle;
}

std::vector<const ArmInfo*> armsToClear(std::vector<const ArmInfo*> idle, const ArmInfo* next,
                                        const GeometricState& state) {
  idle.erase(std::remove_if(idle.begin(), idle.end(),
                            [&](const ArmInfo* arm) {
                              return next != nullptr && arm->name == next->name &&
                                     !state.scene.heldBy(arm->tip_link).empty();
                            }),
             idle.end());
  return idle;
}

OperatorResult applyClearingIdleArms(ManipulationPlan::Operator& op, const ArmInfo* working,
                                     const ArmInfo* next, const GeometricState& start,
                                     const GeometricState& home,
                                     const std::vector<PlanParameter>& values,
                                     ManipulationResources& res,
                                     std::map<std::string, std::string>& attached) {
  OperatorResult first = op.apply(start, values, res, attached);
  if (first.outcome.ok()) return first;
  std::vector<const ArmInfo*> idle =
      idleArmsInTheWay(first.outcome.collisions, working, start, res.arms);
  idle = armsToClear(std::move(idle), next, start);
  if (idle.empty()) return first;
  // The arms go home one after the other, each carrying what it holds.
  OperatorResult cleared{{}, start, {}, 0, 0.0};
  for (const ArmInfo* arm : idle) {
    const JointGroup& group = res.robot->group(arm->group);
    const Eigen::VectorXd goal = home.robot.groupPositions(group);
    if ((cleared.end.robot.groupPositions(group) - goal).cwiseAbs().maxCoeff() < 1e-6) continue;
    syncWorld(*res.world, attached, cleared.end, res.arms);
    const MotionPlanResult motion = planMotion(res, arm->group, cleared.end.robot, goal, cleared);
    if (!motion.solved()) {
      addCounts(first, cleared);
      return first;  // the arm cannot get out of the way: the first failure stands
    }
    cleared.trajectories.push_back(
        makeTrajectory(op.name(), "clear", cleared.end.robot, cleared.end.scene, arm->group,
                       motion.path, cleared.end.scene.heldBy(arm->tip_link), arm->group));
    cleared.end.robot.setGroupPositions(group, motion.path.back());
  }
  if (cleared.trajectories.empty()) return first;
  OperatorResult second = op.apply(cleared.end, values, res, attached);
  addCounts(second, first);
  addCounts(second, cleared);
  if (second.outcome.ok()) {
    second.trajectories.insert(second.trajectories.begin(), cleared.trajectories.begin(),
                               cleared.trajectories.end());
  } else {
    second.end = start;
  }
  return second;
}

}  // namespace refinery::detail
