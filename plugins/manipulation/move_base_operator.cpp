// The base motion of the pick-place interface layer (makeMoveBaseOperator).
#include <algorithm>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "manipulation/operator_support.h"
#include "manipulation/operators.h"
#include "manipulation/world_sync.h"

namespace refinery {

namespace {

using detail::describe;
using detail::makeTrajectory;
using detail::planMotion;

class MoveBaseOperator final : public ManipulationPlan::Operator {
 public:
  MoveBaseOperator(std::string name, MoveBaseBinding b)
      : Operator(std::move(name), {b.from, b.to}), b_(b) {}

  bool feasible(int param, const std::vector<PlanParameter>& values, const GeometricState& initial,
                ManipulationResources& res, std::map<std::string, std::string>& attached) override {
    if (param != b_.to) return true;
    // A base pose is feasible when the robot, as it starts, fits there among the tables
    // and fixed obstacles (movable objects may be cleared by replanning). With arms tucked
    // for base motion it must fit there tucked too: it arrives so, and then unfolds.
    // Tucking only when needed, either posture will do.
    GeometricState state = initial;
    detail::setBasePose(state.robot, baseFromParameter(values[b_.to]));
    const bool fits_as_is = fitsAmongFixedBodies(state, res, attached);
    if (res.settings.tuck_states.empty()) return fits_as_is;
    if (res.settings.tuck_only_when_needed && fits_as_is) return true;
    if (!res.settings.tuck_only_when_needed && !fits_as_is) return false;
    // Otherwise it is decided by whether the robot fits tucked.
    for (const ArmInfo& arm : res.arms) {
      // Which arm holds what later in the plan is not known here: as at the start.
      detail::setArmState(state.robot, arm, baseMotionState(res, state.scene, arm));
    }
    return fitsAmongFixedBodies(state, res, attached);
  }

  OperatorResult apply(const GeometricState& start, const std::vector<PlanParameter>& values,
                       ManipulationResources& res,
                       std::map<std::string, std::string>& attached) override {
    OperatorResult out{{}, start, {}, 0, 0.0};
    const Eigen::Vector3d goal = baseFromParameter(values[b_.to]);
    detail::syncWorld(*res.world, attached, start, res.arms);
    const bool tuck = !res.settings.tuck_states.empty();
    // `when: needed`: first with the arms as they are; a failure then tucks and tries again.
    if (tuck && res.settings.tuck_only_when_needed && drive(res, goal, start, out)) return out;
    const RobotState arms_before = out.end.robot;
    if (!armsForBaseMotion(res, out)) return out;
    if (!drive(res, goal, start, out)) return out;
    untuckArms(res, arms_before, out);
    return out;
  }

 private:
  // The base motion from out.end to `goal`, appended to `out`; false, with the failure in
  // `out`, when the planner finds none.
  bool drive(ManipulationResources& res, const Eigen::Vector3d& goal, const GeometricState& start,
             OperatorResult& out) const {
    const MotionPlanResult motion = planMotion(res, "base", out.end.robot, goal, out);
    if (!motion.solved()) {
      out.outcome.kind = StepOutcome::Kind::MotionFailure;
      out.outcome.detail = std::string("base motion: ") + toString(motion.status) + " (" +
                           describe(motion.collisions) + ")";
      out.outcome.collisions = motion.collisions;
      return false;
    }
    out.outcome = StepOutcome{};
    const RobotState before = out.end.robot;
    detail::setBasePose(out.end.robot, motion.path.back());  // the heading may be turns away
    out.trajectories.push_back(
        makeTrajectory(name(), "base", before, start.scene, "base", motion.path));
    return true;
  }

  // Before the base moves, each arm takes its base-motion pose (OperatorSettings): the
  // free arms tuck first, so that the arm that holds an object has room to fold it in.
  // Where a free arm's tuck meets the holding arm as it holds its object (hanoi_6: the
  // right tuck against the left upper arm, after a grasp high on a tower), the holding
  // arm folds in first instead. False, with the first order's failure in `out`, when an
  // arm cannot get there either way.
  bool armsForBaseMotion(ManipulationResources& res, OperatorResult& out) const {
    if (res.settings.tuck_states.empty()) return true;
    const bool some_arm_holds =
        std::any_of(res.arms.begin(), res.arms.end(),
                    [&](const ArmInfo& a) { return holds(out.end.scene, a); });
    if (!some_arm_holds || res.arms.size() < 2) return armsInOrder(res, /*free_first=*/true, out);
    const OperatorResult before = out;  // only where the other order may be needed
    if (armsInOrder(res, /*free_first=*/true, out)) return true;
    // From where the first order started; its work is spent all the same.
    OperatorResult again{before.outcome, before.end, before.trajectories, 0, 0.0};
    if (armsInOrder(res, /*free_first=*/false, again)) {
      detail::addCounts(again, out);
      out = std::move(again);
      return true;
    }
    detail::addCounts(out, again);
    return false;
  }

  bool armsInOrder(ManipulationResources& res, bool free_first, OperatorResult& out) const {
    for (const bool holding : {!free_first, free_first}) {
      for (const ArmInfo& arm : res.arms) {
        if (holds(out.end.scene, arm) != holding) continue;
        if (!moveArmTo(res, arm, baseMotionState(res, out.end.scene, arm),
                       holding ? "carry" : "tuck", out))
          return false;
      }
    }
    return true;
  }

  // After the base motion, the free arms unfold again to the joint values they had before
  // tucking: the next grasp's transit and IK start from a manipulation posture, as they
  // would without tucking. The arm that carries stays in its carry pose. An arm whose old
  // posture collides at the new base pose (it reached into a tower that now stands where
  // the arm would be) stays tucked: the next transit starts from there, and the base
  // motion, which did arrive, is not failed for a posture nothing needs.
  void untuckArms(ManipulationResources& res, const RobotState& before, OperatorResult& out) const {
    if (res.settings.tuck_states.empty()) return;
    // In the reverse order of tucking: tucked arms may fold one over the other.
    for (auto it = res.arms.rbegin(); it != res.arms.rend(); ++it) {
      const ArmInfo& arm = *it;
      if (holds(out.end.scene, arm)) continue;
      const JointGroup& group = res.robot->group(arm.group);
      const StepOutcome arrived = out.outcome;
      if (!moveArm(res, arm, before.groupPositions(group), "untuck", out)) out.outcome = arrived;
    }
  }

  static bool fitsAmongFixedBodies(const GeometricState& state, ManipulationResources& res,
                                   std::map<std::string, std::string>& attached) {
    detail::syncWorld(*res.world, attached, state, res.arms);
    CollisionReport report;
    if (!res.world->inCollision(&report)) return true;
    const Scene& scene = state.scene.scene();
    for (const auto& contact : report.contacts) {
      for (const auto* name : {&contact.body_a, &contact.body_b}) {
        const int index = scene.bodyIndex(*name);
        if (index >= 0 && scene.bodies()[index].kind != BodyKind::Movable) return false;
      }
    }
    return true;
  }

  static bool holds(const SceneState& scene, const ArmInfo& arm) {
    return !scene.heldBy(arm.tip_link).empty();
  }

  // The SRDF group_state `arm` takes for base motion: carry when it holds something.
  static const std::string& baseMotionState(const ManipulationResources& res,
                                            const SceneState& scene, const ArmInfo& arm) {
    return (holds(scene, arm) ? res.settings.carry_states : res.settings.tuck_states).at(arm.group);
  }

  bool moveArmTo(ManipulationResources& res, const ArmInfo& arm, const std::string& state,
                 const char* phase, OperatorResult& out) const {
    RobotState target = out.end.robot;
    detail::setArmState(target, arm, state);
    return moveArm(res, arm, target.groupPositions(res.robot->group(arm.group)), phase, out);
  }

  // Plans `arm` from out.end to `goal` (nothing when it is there), appending the piece.
  bool moveArm(ManipulationResources& res, const ArmInfo& arm, const Eigen::VectorXd& goal,
               const char* phase, OperatorResult& out) const {
    const JointGroup& group = res.robot->group(arm.group);
    if ((out.end.robot.groupPositions(group) - goal).cwiseAbs().maxCoeff() < 1e-9) return true;
    const MotionPlanResult motion = planMotion(res, arm.group, out.end.robot, goal, out);
    if (!motion.solved()) {
      out.outcome.kind = StepOutcome::Kind::MotionFailure;
      out.outcome.detail = std::string(phase) + " " + arm.name +
                           " arm for base motion: " + toString(motion.status) + " (" +
                           describe(motion.collisions) + ")";
      out.outcome.collisions = motion.collisions;
      return false;
    }
    out.trajectories.push_back(makeTrajectory(name(), phase, out.end.robot, out.end.scene,
                                              arm.group, motion.path, "", arm.group));
    out.end.robot.setGroupPositions(group, motion.path.back());
    return true;
  }

  MoveBaseBinding b_;
};

}  // namespace

std::unique_ptr<ManipulationPlan::Operator> makeMoveBaseOperator(std::string name,
                                                                 MoveBaseBinding binding) {
  return std::make_unique<MoveBaseOperator>(std::move(name), binding);
}

}  // namespace refinery
