#include "manipulation/world_sync.h"

#include <cmath>

#include "refinery/error.h"

namespace refinery::detail {

Pose horizontalToolPose(const Eigen::Vector3d& position, double yaw,
                        const Eigen::Vector3d& approach) {
  // world_R_tool at yaw 0 has the approach along world x and `up` along world z; its rows
  // are the tool axes that land on world x, y and z.
  const Eigen::Vector3d up = std::abs(approach.x()) > 0.5 ? Eigen::Vector3d::UnitZ().eval()
                                                          : Eigen::Vector3d::UnitX().eval();
  Eigen::Matrix3d convention;
  convention.row(0) = approach.transpose();
  convention.row(1) = up.cross(approach).transpose();
  convention.row(2) = up.transpose();
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * convention;
  pose.translation() = position;
  return pose;
}

Pose downwardToolPose(const Eigen::Vector3d& position, double yaw,
                      const Eigen::Vector3d& approach) {
  // The side-grasp convention at yaw 0 (approach along world x), tipped forward a quarter
  // turn about world y: the approach goes down, the side grasp's up goes along x.
  const Pose side = horizontalToolPose(Eigen::Vector3d::Zero(), 0.0, approach);
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                  side.linear();
  pose.translation() = position;
  return pose;
}

Eigen::Vector3d basePose(const RobotState& state) {
  // A fixed-base robot stands where its root link is: the world origin.
  if (!state.model().hasGroup("base")) return Eigen::Vector3d::Zero();
  const JointGroup& base = state.model().group("base");
  if (base.variables.size() != 3)
    throw ModelError("robot group 'base' must have 3 variables (x, y, theta)");
  return state.groupPositions(base);
}

void setBasePose(RobotState& state, const Eigen::Vector3d& base) {
  if (!state.model().hasGroup("base")) {
    // Only the start's base pose is ever asked of a robot without a base (reach.h).
    if (base.norm() > 1e-9)
      throw Error("robot '" + state.model().name() + "' has no 'base' group and cannot move");
    return;
  }
  state.setGroupPositions(state.model().group("base"), base);
}

void syncWorld(CollisionWorld& world, std::map<std::string, std::string>& attached,
               const GeometricState& state, const std::vector<ArmInfo>& arms) {
  world.setRobotState(state.robot);
  for (const auto& body : state.scene.scene().bodies()) {
    if (body.kind != BodyKind::Movable) continue;
    const auto* attachment = state.scene.attachment(body.name);
    const auto it = attached.find(body.name);
    if (attachment != nullptr) {
      if (it == attached.end() || it->second != attachment->link) {
        if (it != attached.end()) world.detachObject(body.name);
        world.attachObject(body.name, attachment->link, attachment->link_T_object);
        attached[body.name] = attachment->link;
      }
    } else {
      if (it != attached.end()) {
        world.detachObject(body.name);
        attached.erase(it);
      }
      world.setObjectPose(body.name, state.scene.pose(body.name));
    }
    allowTables(world, state.scene.scene(), body.name, attachment == nullptr);
    for (const auto& arm : arms) {
      allowHand(world, arm, body.name, attachment != nullptr && attachment->link == arm.tip_link);
    }
  }
  // Resting objects may touch each other (one stands on another); a held one may not.
  const auto& bodies = state.scene.scene().bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].kind != BodyKind::Movable) continue;
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (bodies[j].kind != BodyKind::Movable) continue;
      world.setCollisionAllowed(bodies[i].name, bodies[j].name,
                                state.scene.attachment(bodies[i].name) == nullptr &&
                                    state.scene.attachment(bodies[j].name) == nullptr);
    }
  }
  world.setRobotState(state.robot);
}

void allowHand(CollisionWorld& world, const ArmInfo& arm, const std::string& object, bool allowed) {
  for (const auto& link : arm.hand_links) world.setCollisionAllowed(link, object, allowed);
}

void allowTables(CollisionWorld& world, const Scene& scene, const std::string& object,
                 bool allowed) {
  for (const auto& table : scene.bodyNames(BodyKind::Table))
    world.setCollisionAllowed(object, table, allowed);
}

void allowSupports(CollisionWorld& world, const Scene& scene, const std::string& object,
                   const std::string& support, bool allowed) {
  allowTables(world, scene, object, allowed);
  if (!support.empty()) world.setCollisionAllowed(object, support, allowed);
}

std::string supportOf(const SceneState& state, const std::string& object) {
  if (state.attachment(object) != nullptr) return "";
  const Scene& scene = state.scene();
  const Eigen::Vector3d at = state.pose(object).translation();
  const double bottom = at.z() - scene.body(object).bottom_offset;
  for (const auto& name : scene.bodyNames(BodyKind::Movable)) {
    if (name == object || state.attachment(name) != nullptr) continue;
    const Eigen::Vector3d below = state.pose(name).translation();
    const double top = below.z() + scene.body(name).bottom_offset;
    if (std::abs(top - bottom) < 0.01 &&
        (below - at).head<2>().norm() < horizontalRadius(scene.body(name)))
      return name;
  }
  return "";
}

std::optional<CollisionReport> checkSegment(CollisionWorld& world, RobotState state,
                                            const JointGroup& group, const Eigen::VectorXd& from,
                                            const Eigen::VectorXd& to, double step,
                                            std::size_t* checks) {
  const double span = (to - from).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / step)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    state.setGroupPositions(group, from + t * (to - from));
    world.setRobotState(state);
    if (checks != nullptr) ++*checks;
    CollisionReport report;
    if (world.inCollision(&report)) return report;
  }
  return std::nullopt;
}

}  // namespace refinery::detail
