#include "manipulation/idle_arms.h"

#include <algorithm>
#include <optional>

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
  OperatorResult last = op.apply(start, values, res, attached);
  if (last.outcome.ok()) return last;
  // Where an arm in the way goes: home first; then, for an empty arm the domain tucks for
  // base motion, its tuck state (its home posture may be what is in the way).
  auto homePosture = [&](const ArmInfo& arm) -> std::optional<Eigen::VectorXd> {
    return home.robot.groupPositions(res.robot->group(arm.group));
  };
  auto tuckPosture = [&](const ArmInfo& arm,
                         const GeometricState& now) -> std::optional<Eigen::VectorXd> {
    const auto state = res.settings.tuck_states.find(arm.group);
    if (state == res.settings.tuck_states.end() || !now.scene.heldBy(arm.tip_link).empty())
      return std::nullopt;
    RobotState target = now.robot;
    setArmState(target, arm, state->second);
    return target.groupPositions(res.robot->group(arm.group));
  };
  OperatorResult cleared{{}, start, {}, 0, 0.0};  // the arms' motions, one after the other
  OperatorResult spent{{}, start, {}, 0, 0.0};    // the work of the attempts that failed
  for (const bool tuck : {false, true}) {
    const std::vector<const ArmInfo*> idle =
        armsToClear(idleArmsInTheWay(last.outcome.collisions, working, cleared.end, res.arms), next,
                    cleared.end);
    bool moved = false;
    bool stuck = false;
    for (const ArmInfo* arm : idle) {
      const JointGroup& group = res.robot->group(arm->group);
      const std::optional<Eigen::VectorXd> goal =
          tuck ? tuckPosture(*arm, cleared.end) : homePosture(*arm);
      if (!goal || (cleared.end.robot.groupPositions(group) - *goal).cwiseAbs().maxCoeff() < 1e-6)
        continue;
      syncWorld(*res.world, attached, cleared.end, res.arms);
      const MotionPlanResult motion =
          planMotion(res, arm->group, cleared.end.robot, *goal, cleared);
      if (!motion.solved()) {
        stuck = true;  // the arm cannot get out of the way: the failure before stands
        break;
      }
      cleared.trajectories.push_back(
          makeTrajectory(op.name(), "clear", cleared.end.robot, cleared.end.scene, arm->group,
                         motion.path, cleared.end.scene.heldBy(arm->tip_link), arm->group));
      cleared.end.robot.setGroupPositions(group, motion.path.back());
      moved = true;
    }
    if (stuck) break;
    if (!moved) continue;
    OperatorResult again = op.apply(cleared.end, values, res, attached);
    if (again.outcome.ok()) {
      addCounts(again, last);
      addCounts(again, spent);
      addCounts(again, cleared);
      again.trajectories.insert(again.trajectories.begin(), cleared.trajectories.begin(),
                                cleared.trajectories.end());
      return again;
    }
    addCounts(spent, last);
    last = std::move(again);
  }
  addCounts(last, spent);
  addCounts(last, cleared);
  last.end = start;
  return last;
}

}  // namespace refinery::detail
