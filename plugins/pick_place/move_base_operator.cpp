// The base motion of the pick-place interface layer (makeMoveBaseOperator).
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "pick_place/operator_support.h"
#include "pick_place/operators.h"
#include "pick_place/world_sync.h"

namespace refinery {

namespace {

using detail::describe;
using detail::makeTrajectory;
using detail::planMotion;

class MoveBaseOperator final : public PickPlaceRefinement::Operator {
 public:
  MoveBaseOperator(std::string name, MoveBaseBinding b)
      : Operator(std::move(name), {b.from, b.to}), b_(b) {}

  bool feasible(int param, const std::vector<PlanParameter>& values, const GeometricState& initial,
                PickPlaceResources& res, std::map<std::string, std::string>& attached) override {
    if (param != b_.to) return true;
    // A base pose is feasible when the robot, as it starts, fits there among the tables
    // and fixed obstacles (movable objects may be cleared by replanning).
    GeometricState state = initial;
    detail::setBasePose(state.robot, baseFromParameter(values[b_.to]));
    detail::syncWorld(*res.world, attached, state, res.arms);
    CollisionReport report;
    if (!res.world->inCollision(&report)) return true;
    const Scene& scene = initial.scene.scene();
    for (const auto& contact : report.contacts) {
      for (const auto* name : {&contact.body_a, &contact.body_b}) {
        const int index = scene.bodyIndex(*name);
        if (index >= 0 && scene.bodies()[index].kind != BodyKind::Movable) return false;
      }
    }
    return true;
  }

  OperatorResult apply(const GeometricState& start, const std::vector<PlanParameter>& values,
                       PickPlaceResources& res,
                       std::map<std::string, std::string>& attached) override {
    OperatorResult out{{}, start, {}, false, 0.0};
    const Eigen::Vector3d goal = baseFromParameter(values[b_.to]);
    detail::syncWorld(*res.world, attached, start, res.arms);
    const MotionPlanResult motion = planMotion(res, "base", start.robot, goal, out);
    if (!motion.solved()) {
      out.outcome.kind = StepOutcome::Kind::MotionFailure;
      out.outcome.detail = std::string("base motion: ") + toString(motion.status) + " (" +
                           describe(motion.collisions) + ")";
      out.outcome.collisions = motion.collisions;
      return out;
    }
    detail::setBasePose(out.end.robot, motion.path.back());  // the heading may be turns away
    out.trajectories.push_back(
        makeTrajectory(name(), "base", start.robot, start.scene, "base", motion.path));
    return out;
  }

 private:
  MoveBaseBinding b_;
};

}  // namespace

std::unique_ptr<PickPlaceRefinement::Operator> makeMoveBaseOperator(std::string name,
                                                                    MoveBaseBinding binding) {
  return std::make_unique<MoveBaseOperator>(std::move(name), binding);
}

}  // namespace refinery
