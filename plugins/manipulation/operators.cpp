// The grasp and putdown operators; the base motion, which shares only the helpers of
// operator_support.h with them, is in move_base_operator.cpp.
#include "manipulation/operators.h"

#include <cmath>

#include "manipulation/operator_support.h"
#include "manipulation/straight_pieces.h"
#include "manipulation/world_sync.h"
#include "refinery/error.h"

namespace refinery {

ManipulationPlan::Operator::~Operator() = default;

namespace {

using detail::ArmPath;
using detail::checkPiece;
using detail::continueFrom;
using detail::describe;
using detail::downwardToolPose;
using detail::horizontalToolPose;
using detail::makeTrajectory;
using detail::PieceResult;
using detail::planMotion;
using detail::solveStraightPiece;
using detail::solveWithPostureRetries;

StepOutcome violation(std::string predicate, std::vector<int> params, std::string detail_text,
                      CollisionReport report = {}) {
  StepOutcome out;
  out.kind = StepOutcome::Kind::PreconditionViolation;
  out.predicate = std::move(predicate);
  for (int p : params)  // -1: a base pose the plan does not have (fixed base)
    if (p >= 0) out.violated_parameters.push_back(p);
  out.detail = std::move(detail_text);
  out.collisions = std::move(report);
  return out;
}

struct GraspPoses {
  Pose pre, grasp, lift;
};

std::optional<GraspPoses> graspPoses(const Eigen::VectorXd& value, const Pose& object,
                                     const SceneBody& body, const ArmInfo& arm,
                                     const OperatorSettings& settings) {
  const Eigen::Vector3d centre = object.translation();
  const Eigen::Vector3d pre = centre + value.head<3>();
  const Eigen::Vector2d toward = centre.head<2>() - pre.head<2>();
  const double half = std::max(body.bottom_offset, 1e-3);
  const double margin = std::min(settings.grasp_height_margin, 0.9 * half);
  GraspPoses poses;
  if (toward.norm() < horizontalRadius(body) + settings.min_standoff) {
    // Not beside the object: from above it, if the gripper may, else no grasp.
    const double top = centre.z() + half;
    if (!settings.top_grasps || pre.z() < top + settings.min_standoff) return std::nullopt;
    // The sample's horizontal offset, however small, turns the hand about the vertical.
    const double yaw = toward.norm() > 1e-9 ? std::atan2(-toward.y(), -toward.x()) : 0.0;
    poses.pre =
        downwardToolPose(Eigen::Vector3d(centre.x(), centre.y(), pre.z()), yaw, arm.approach_axis);
    poses.grasp = downwardToolPose(Eigen::Vector3d(centre.x(), centre.y(), top - margin), yaw,
                                   arm.approach_axis);
  } else {
    const double yaw = std::atan2(toward.y(), toward.x());
    const double z = std::clamp(pre.z(), centre.z() - half + margin, centre.z() + half - margin);
    poses.pre = horizontalToolPose(pre, yaw, arm.approach_axis);
    poses.grasp =
        horizontalToolPose(Eigen::Vector3d(centre.x(), centre.y(), z), yaw, arm.approach_axis);
  }
  poses.lift = poses.grasp;
  poses.lift.translation().z() += settings.lift_height;
  return poses;
}

/// How an object is held when the plan does not say (no grasp of it yet): at the tool
/// frame's origin, upright, as a side grasp holds it.
Pose defaultHold(const ArmInfo& arm) {
  return horizontalToolPose(Eigen::Vector3d::Zero(), 0.0, arm.approach_axis).inverse();
}

/// The tool orientation that sets the object held as `link_T_object` down upright, the
/// hand heading along `yaw`: its approach axis horizontal along `yaw` when it holds the
/// object from the side, or the axis that is up in a side grasp when from above.
Eigen::Matrix3d uprightToolRotation(const Pose& link_T_object, double yaw, const ArmInfo& arm) {
  const Eigen::Matrix3d object_R_tool = link_T_object.linear().transpose();
  Eigen::Vector3d along = object_R_tool * arm.approach_axis;  // in the object's frame
  if (along.head<2>().norm() < 0.5) {
    const Pose side = horizontalToolPose(Eigen::Vector3d::Zero(), 0.0, arm.approach_axis);
    along = object_R_tool * (side.linear().transpose() * Eigen::Vector3d::UnitZ());
  }
  const double object_yaw = yaw - std::atan2(along.y(), along.x());
  return Eigen::AngleAxisd(object_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * object_R_tool;
}

struct PlacePoses {
  Pose pre, place;
};

PlacePoses placePoses(const Eigen::VectorXd& value, const Eigen::Vector3d& rest,
                      const Pose& link_T_object, const ArmInfo& arm,
                      const OperatorSettings& settings) {
  const Eigen::Vector3d toward = -value.head<3>();
  const double yaw = toward.head<2>().norm() > 1e-9 ? std::atan2(toward.y(), toward.x()) : 0.0;
  PlacePoses poses;
  const Eigen::Matrix3d rotation = uprightToolRotation(link_T_object, yaw, arm);
  const Eigen::Vector3d held = rotation * link_T_object.translation();  // tool -> object
  const Eigen::Vector3d target = rest + Eigen::Vector3d(0, 0, settings.place_clearance);
  Eigen::Vector3d pre = rest + value.head<3>();
  // The pre-place keeps the object off its surface: a value that rests it exactly there
  // is a place from the side, not a collision with the support.
  pre.z() = std::max(pre.z(), rest.z() + 2.0 * settings.place_clearance - held.z());
  poses.pre = Pose::Identity();
  poses.pre.linear() = rotation;
  poses.pre.translation() = pre;
  poses.place = poses.pre;
  poses.place.translation() = target - held;
  return poses;
}

/// Where the object's frame comes to rest in a region (its centre, standing on the surface).
Eigen::Vector3d restPoint(const SceneRegion& region, const SceneBody& body) {
  return region.pose.translation() + Eigen::Vector3d(0, 0, body.bottom_offset);
}

RobotState nominalState(const GeometricState& initial, const std::vector<PlanParameter>& values,
                        int base) {
  RobotState state = initial.robot;
  if (base >= 0 && values[base].assigned)
    detail::setBasePose(state, baseFromParameter(values[base]));
  return state;
}

/// Solves the arm's IK for `target`, from `state`; on success `state` holds the solution.
bool solveInto(ManipulationResources& res, RobotState& state, const ArmInfo& arm,
               const Pose& target) {
  const auto solution = res.ik(state, arm, target, res.rng);
  if (!solution) return false;
  state.setGroupPositions(state.model().group(arm.group), *solution);
  return true;
}

/// The trajectories of a grasp or a putdown: the arm's transit to the pre-pose `a`, then
/// the straight pieces `first_path` from `a` (`first`, among the objects as they start)
/// and `second_path` from `b` (`second`, among the objects as they end).
void addArmTrajectories(OperatorResult& out, const std::string& action, const std::string& group,
                        const GeometricState& start, const std::vector<Eigen::VectorXd>& transit,
                        const std::string& object, const char* first, const RobotState& a,
                        const ArmPath& first_path, const char* second, const RobotState& b,
                        const ArmPath& second_path) {
  out.trajectories.push_back(
      makeTrajectory(action, "transit", start.robot, start.scene, group, transit));
  out.trajectories.push_back(
      makeTrajectory(action, first, a, start.scene, group, first_path, object, group));
  out.trajectories.push_back(
      makeTrajectory(action, second, b, out.end.scene, group, second_path, object, group));
}

/// Plans the arm's transit from where it starts to `pre`, among the objects as they start.
/// Grasps and putdowns call it after their straight pieces passed their checks: those
/// cost a few collision checks, a transit costs a motion-planner call, which a colliding
/// piece would waste (and would have earned a learned sampler the reward of a successful
/// call for a pose that cannot work). The transit cannot change the pieces: it ends at
/// `pre` up to whole turns of continuous joints, and continueFrom shifts the states after
/// it by the same turns.
MotionPlanResult planTransit(ManipulationResources& res, const ArmInfo& arm,
                             const GeometricState& start, const RobotState& pre,
                             std::map<std::string, std::string>& attached, OperatorResult& out,
                             const char* what) {
  detail::syncWorld(*res.world, attached, start, res.arms);
  const JointGroup& group = start.robot.model().group(arm.group);
  MotionPlanResult transit =
      planMotion(res, arm.group, start.robot, pre.groupPositions(group), out);
  if (!transit.solved()) {
    out.end = start;
    out.outcome.kind = StepOutcome::Kind::MotionFailure;
    out.outcome.detail = std::string("transit to the ") + what + ": " + toString(transit.status) +
                         " (" + describe(transit.collisions) + ")";
    out.outcome.collisions = transit.collisions;
  }
  return transit;
}

class GraspOperator final : public ManipulationPlan::Operator {
 public:
  GraspOperator(std::string name, GraspBinding b)
      : Operator(std::move(name), {b.grasp, b.base}), b_(std::move(b)) {}

  bool feasible(int param, const std::vector<PlanParameter>& values, const GeometricState& initial,
                ManipulationResources& res,
                std::map<std::string, std::string>& /*attached*/) override {
    if (param != b_.grasp) return true;
    const SceneBody& body = initial.scene.scene().body(b_.object);
    const auto poses = graspPoses(values[b_.grasp].value.values, initial.scene.pose(b_.object),
                                  body, b_.arm, res.settings);
    if (!poses) return false;
    RobotState state = nominalState(initial, values, b_.base);
    return solveInto(res, state, b_.arm, poses->pre) && solveInto(res, state, b_.arm, poses->grasp);
  }

  const ArmInfo* arm() const override { return &b_.arm; }
  int baseParameter() const override { return b_.base; }
  std::pair<std::string, std::string> obstructionTarget(
      const std::vector<PlanParameter>& values) const override {
    return {values[b_.grasp].name, b_.object};
  }

  OperatorResult apply(const GeometricState& start, const std::vector<PlanParameter>& values,
                       ManipulationResources& res,
                       std::map<std::string, std::string>& attached) override {
    OperatorResult out{{}, start, {}, 0, 0.0};
    const int gp = b_.grasp;
    if (!start.scene.heldBy(b_.arm.tip_link).empty()) {
      out.outcome =
          violation("(empty " + b_.arm.name + ")", {gp}, "the gripper already holds something");
      return out;
    }
    if (start.scene.attachment(b_.object) != nullptr) {
      out.outcome =
          violation("(not (held " + b_.object + "))", {gp}, b_.object + " is already held");
      return out;
    }
    const SceneBody& body = start.scene.scene().body(b_.object);
    const Pose object = start.scene.pose(b_.object);
    const auto poses = graspPoses(values[gp].value.values, object, body, b_.arm, res.settings);
    if (!poses) {
      out.outcome = violation("(valid-grasp " + values[gp].name + ")", {gp},
                              "the pre-grasp lies inside the object");
      return out;
    }
    const JointGroup& arm = start.robot.model().group(b_.arm.group);
    RobotState pre = start.robot;
    RobotState grasp = start.robot;
    RobotState lift = start.robot;
    ArmPath approach_path;
    ArmPath lift_path;
    // The straight pieces first (see planTransit).
    detail::syncWorld(*res.world, attached, start, res.arms);
    const PieceResult approach = solveWithPostureRetries(
        res, start.robot, b_.arm,
        [&](const RobotState& seed) {
          pre = seed;
          return solveInto(res, pre, b_.arm, poses->pre) &&
                 solveStraightPiece(res, b_.arm, pre, poses->pre, poses->grasp, grasp,
                                    approach_path) &&
                 solveStraightPiece(res, b_.arm, grasp, poses->grasp, poses->lift, lift, lift_path);
        },
        [&] {
          // The fingers close around it: allowed for the approach only (once attached, the
          // world sync allows the holding hand).
          const detail::HandContactScope touching(*res.world, b_.arm, b_.object);
          return checkPiece(res, out, pre, arm, approach_path);
        });
    if (!approach.ik_solved) {
      out.outcome = violation("(ik-feasible " + values[gp].name + ")", {gp, b_.base},
                              "no IK solution for the grasp from this base pose");
      return out;
    }
    out.ik_solved = true;
    if (approach.hit) {
      out.outcome = violation("(collision-free approach " + values[gp].name + ")", {gp},
                              "the approach collides: " + describe(*approach.hit), *approach.hit);
      return out;
    }
    // Grasp: the object now moves with the tool frame.
    const Pose tip = grasp.linkPose(grasp.model().linkIndex(b_.arm.tip_link));
    const Pose link_T_object = tip.inverse() * object;
    out.end.scene.attach(b_.object, b_.arm.tip_link, link_T_object);
    out.end.robot = grasp;
    detail::syncWorld(*res.world, attached, out.end, res.arms);
    const std::string below = detail::supportOf(start.scene, b_.object);
    std::optional<CollisionReport> hit;
    {
      // It leaves what it stood on: contact allowed for the lift only.
      const detail::SupportContactScope leaving(*res.world, start.scene.scene(), b_.object, below);
      hit = checkPiece(res, out, grasp, arm, lift_path);
    }
    if (!hit) {
      res.world->setRobotState(lift);
      CollisionReport report;
      ++out.collision_checks;
      if (res.world->inCollision(&report)) hit = report;
    }
    if (hit) {
      out.outcome = violation("(collision-free lift " + values[gp].name + ")", {gp},
                              "the lift collides: " + describe(*hit), *hit);
      out.end = start;
      return out;
    }
    const MotionPlanResult transit =
        planTransit(res, b_.arm, start, pre, attached, out, "pre-grasp");
    if (!transit.solved()) return out;
    continueFrom(transit.path.back(), arm, {&pre, &grasp, &lift}, {&approach_path, &lift_path});
    out.end.robot = lift;
    addArmTrajectories(out, name(), b_.arm.group, start, transit.path, b_.object, "approach", pre,
                       approach_path, "lift", grasp, lift_path);
    if (!below.empty()) out.trajectories.back().notes[detail::kNoteSupport] = below;
    return out;
  }

 private:
  GraspBinding b_;
};

class PutdownOperator final : public ManipulationPlan::Operator {
 public:
  PutdownOperator(std::string name, PutdownBinding b)
      : Operator(std::move(name), b.grasp >= 0 ? std::vector<int>{b.putdown, b.grasp, b.base}
                                               : std::vector<int>{b.putdown, b.base}),
        b_(std::move(b)) {}

  bool feasible(int param, const std::vector<PlanParameter>& values, const GeometricState& initial,
                ManipulationResources& res,
                std::map<std::string, std::string>& /*attached*/) override {
    if (param != b_.putdown) return true;
    const SceneBody& body = initial.scene.scene().body(b_.object);
    // The object is held as the plan's grasp of it holds it (or, without one, at the
    // tool frame's origin).
    Pose link_T_object = defaultHold(b_.arm);
    if (b_.grasp >= 0 && values[b_.grasp].assigned) {
      const auto grasp = graspPoses(values[b_.grasp].value.values, initial.scene.pose(b_.object),
                                    body, b_.arm, res.settings);
      if (grasp) link_T_object = grasp->grasp.inverse() * initial.scene.pose(b_.object);
    }
    const auto poses =
        placePoses(values[b_.putdown].value.values, b_.rest, link_T_object, b_.arm, res.settings);
    RobotState state = nominalState(initial, values, b_.base);
    return solveInto(res, state, b_.arm, poses.pre) && solveInto(res, state, b_.arm, poses.place);
  }

  const ArmInfo* arm() const override { return &b_.arm; }
  int baseParameter() const override { return b_.base; }
  std::pair<std::string, std::string> obstructionTarget(
      const std::vector<PlanParameter>& values) const override {
    return {values[b_.putdown].name, b_.object};
  }

  OperatorResult apply(const GeometricState& start, const std::vector<PlanParameter>& values,
                       ManipulationResources& res,
                       std::map<std::string, std::string>& attached) override {
    OperatorResult out{{}, start, {}, 0, 0.0};
    const int pd = b_.putdown;
    std::vector<int> blame{pd};
    if (b_.grasp >= 0) blame.push_back(b_.grasp);
    const auto* held = start.scene.attachment(b_.object);
    if (held == nullptr || held->link != b_.arm.tip_link) {
      out.outcome = violation("(holding " + b_.arm.name + " " + b_.object + ")", blame,
                              b_.arm.name + " arm does not hold " + b_.object);
      return out;
    }
    const Eigen::Vector3d rest_point = restPointIn(start.scene);
    const PlacePoses poses =
        placePoses(values[pd].value.values, rest_point, held->link_T_object, b_.arm, res.settings);
    const JointGroup& arm = start.robot.model().group(b_.arm.group);
    RobotState pre = start.robot;
    RobotState place = start.robot;
    ArmPath place_path;
    // The straight pieces first (see planTransit).
    detail::syncWorld(*res.world, attached, start, res.arms);
    {
      // It comes down onto the surface (or the object below): contact allowed for the place
      // only (once it rests there, the world sync allows it).
      const detail::SupportContactScope arriving(*res.world, start.scene.scene(), b_.object,
                                                 b_.support);
      const PieceResult placing = solveWithPostureRetries(
          res, start.robot, b_.arm,
          [&](const RobotState& seed) {
            pre = seed;
            return solveInto(res, pre, b_.arm, poses.pre) &&
                   solveStraightPiece(res, b_.arm, pre, poses.pre, poses.place, place, place_path);
          },
          [&] { return checkPiece(res, out, pre, arm, place_path); });
      if (!placing.ik_solved) {
        std::vector<int> ik_blame = blame;
        ik_blame.push_back(b_.base);
        out.outcome = violation("(ik-feasible " + values[pd].name + ")", ik_blame,
                                "no IK solution for the putdown from this base pose");
        return out;
      }
      out.ik_solved = true;
      if (placing.hit) {
        out.outcome =
            violation("(collision-free place " + values[pd].name + ")", blame,
                      "the placing motion collides: " + describe(*placing.hit), *placing.hit);
        return out;
      }
    }
    // Release: the object comes to rest on the surface below where it was let go.
    Pose rest = place.linkPose(place.model().linkIndex(b_.arm.tip_link)) * held->link_T_object;
    rest.translation().z() = rest_point.z();
    if (rest.linear()(2, 2) > 0.9) {
      // Set down upright, it settles flat on the surface: the IK's orientation tolerance
      // does not tilt where it rests.
      const double yaw = std::atan2(rest.linear()(1, 0), rest.linear()(0, 0));
      rest.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    if (!restsWhereWanted(start.scene, rest.translation(), rest_point)) {
      const std::string where = b_.support.empty() ? b_.region : b_.support;
      out.outcome = violation(
          std::string(b_.support.empty() ? "(in-region " : "(on ") + b_.object + " " + where + ")",
          {pd}, b_.object + " would not rest " + (b_.support.empty() ? "inside " : "on ") + where);
      return out;
    }
    out.end.scene.detach(b_.object, rest);
    out.end.robot = place;
    detail::syncWorld(*res.world, attached, out.end, res.arms);
    // The retreat goes back along the place's own line.
    ArmPath retreat_path = detail::reversed(place_path);
    std::optional<CollisionReport> hit;
    {
      const detail::HandContactScope opening(*res.world, b_.arm, b_.object);  // around it
      hit = checkPiece(res, out, place, arm, retreat_path);
    }
    if (hit) {
      out.outcome = violation("(collision-free retreat " + values[pd].name + ")", blame,
                              "the retreat collides: " + describe(*hit), *hit);
      out.end = start;
      return out;
    }
    const MotionPlanResult transit =
        planTransit(res, b_.arm, start, pre, attached, out, "pre-place");
    if (!transit.solved()) return out;
    continueFrom(transit.path.back(), arm, {&pre, &place}, {&place_path, &retreat_path});
    out.end.robot = pre;
    addArmTrajectories(out, name(), b_.arm.group, start, transit.path, b_.object, "place", pre,
                       place_path, "retreat", place, retreat_path);
    if (!b_.support.empty())
      out.trajectories[out.trajectories.size() - 2].notes[detail::kNoteSupport] = b_.support;
    return out;
  }

 private:
  /// Where the object's frame comes to rest: the region's centre on its surface, or the
  /// top of the support object where it stands in `scene`.
  Eigen::Vector3d restPointIn(const SceneState& scene) const {
    const Scene& s = scene.scene();
    const SceneBody& body = s.body(b_.object);
    if (b_.support.empty()) return restPoint(s.region(b_.region), body);
    return scene.pose(b_.support).translation() +
           Eigen::Vector3d(0, 0, s.body(b_.support).bottom_offset + body.bottom_offset);
  }

  /// Whether an object let go at `at` rests in the region, or on the support (its axis
  /// within a third of the support's radius of the support's).
  bool restsWhereWanted(const SceneState& scene, const Eigen::Vector3d& at,
                        const Eigen::Vector3d& rest_point) const {
    if (b_.support.empty()) {
      const SceneRegion& region = scene.scene().region(b_.region);
      return region.contains(Eigen::Vector3d(at.x(), at.y(), region.pose.translation().z()), 0.01);
    }
    const double radius = horizontalRadius(scene.scene().body(b_.support));
    return (at - rest_point).head<2>().norm() <= radius / 3.0;
  }

  PutdownBinding b_;
};

}  // namespace

Eigen::Vector3d baseFromParameter(const PlanParameter& parameter) {
  const Eigen::VectorXd& v = parameter.value.values;
  if (parameter.fixed) return Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Vector3d centre = parameter.frame.translation();
  const double x = centre.x() + v[0];
  const double y = centre.y() + v[1];
  return Eigen::Vector3d(x, y, std::atan2(centre.y() - y, centre.x() - x));
}

std::unique_ptr<ManipulationPlan::Operator> makeGraspOperator(std::string name,
                                                              GraspBinding binding) {
  return std::make_unique<GraspOperator>(std::move(name), std::move(binding));
}
std::unique_ptr<ManipulationPlan::Operator> makePutdownOperator(std::string name,
                                                                PutdownBinding binding) {
  return std::make_unique<PutdownOperator>(std::move(name), std::move(binding));
}

}  // namespace refinery
