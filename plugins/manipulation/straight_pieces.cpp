#include "manipulation/straight_pieces.h"

#include <algorithm>
#include <cmath>

#include "manipulation/world_sync.h"
#include "refinery/robot_model.h"

namespace refinery::detail {

namespace {

/// The pose a fraction `t` of the way from `a` to `b`: position on the line, orientation
/// on the shortest turn between the two.
Pose interpolate(const Pose& a, const Pose& b, double t) {
  const Eigen::Quaterniond qa(a.linear());
  const Eigen::Quaterniond qb(b.linear());
  Pose out = Pose::Identity();
  out.linear() = qa.slerp(t, qb).toRotationMatrix();
  out.translation() = (1.0 - t) * a.translation() + t * b.translation();
  return out;
}

/// The IK keeps continuous joints in [-pi, pi]: turns each of them by whole turns to lie
/// nearest `previous`, so that the piece does not spin a wrist around where the angle
/// crosses pi.
void unwrapNear(Eigen::VectorXd& q, const Eigen::VectorXd& previous, const JointGroup& group,
                const RobotModel& model) {
  const auto& limits = model.variableLimits();
  for (std::size_t i = 0; i < group.variables.size(); ++i) {
    const VariableLimits& l = limits[static_cast<std::size_t>(group.variables[i])];
    if (l.bounded || !std::isfinite(l.lower) || !std::isfinite(l.upper)) continue;
    const auto k = static_cast<Eigen::Index>(i);
    q[k] = previous[k] + std::remainder(q[k] - previous[k], 2.0 * M_PI);
  }
}

constexpr double kWaypointTurn = 0.1;  ///< rad of the tool's turn between waypoints

}  // namespace

bool solveStraightPiece(ManipulationResources& res, const ArmInfo& arm, const RobotState& from,
                        const Pose& from_pose, const Pose& to_pose, RobotState& to, ArmPath& path) {
  const JointGroup& group = from.model().group(arm.group);
  path.assign(1, from.groupPositions(group));
  to = from;
  const double step = res.settings.cartesian_step;
  int waypoints = 1;
  if (step > 0.0) {
    const double distance = (to_pose.translation() - from_pose.translation()).norm();
    const double turn =
        Eigen::AngleAxisd(from_pose.linear().transpose() * to_pose.linear()).angle();
    // (The 1e-9: a 10 cm piece at 2 cm is five waypoints, not six by a rounding.)
    waypoints = std::max({1, static_cast<int>(std::ceil(distance / step - 1e-9)),
                          static_cast<int>(std::ceil(turn / kWaypointTurn - 1e-9))});
  }
  for (int k = 1; k <= waypoints; ++k) {
    const Pose target =
        k == waypoints ? to_pose : interpolate(from_pose, to_pose, double(k) / waypoints);
    const auto solution = res.ik(to, arm, target, res.rng);
    if (!solution) return false;
    Eigen::VectorXd q = *solution;
    if (step > 0.0) {
      unwrapNear(q, path.back(), group, from.model());
      if ((q - path.back()).cwiseAbs().maxCoeff() > res.settings.cartesian_max_jump) return false;
    }
    to.setGroupPositions(group, q);
    path.push_back(q);
  }
  return true;
}

ArmPath reversed(ArmPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

std::optional<CollisionReport> checkPiece(ManipulationResources& res, OperatorResult& out,
                                          const RobotState& state, const JointGroup& group,
                                          const ArmPath& path) {
  ++out.straight_checks;
  for (std::size_t i = 1; i < path.size(); ++i) {
    auto hit = checkSegment(*res.world, state, group, path[i - 1], path[i], res.settings.check_step,
                            &out.collision_checks);
    if (hit) return hit;
  }
  return std::nullopt;
}

void continueFrom(const Eigen::VectorXd& reached, const JointGroup& group,
                  std::initializer_list<RobotState*> states,
                  std::initializer_list<ArmPath*> paths) {
  const Eigen::VectorXd shift = reached - states.begin()[0]->groupPositions(group);
  for (RobotState* state : states)
    state->setGroupPositions(group, state->groupPositions(group) + shift);
  for (ArmPath* path : paths)
    for (Eigen::VectorXd& q : *path) q += shift;
}

}  // namespace refinery::detail
