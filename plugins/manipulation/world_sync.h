#pragma once
// Internal helpers of the pick-place operators: keeping the collision world in step with
// a GeometricState, base poses, and collision checks along straight joint-space segments.

#include <map>
#include <optional>
#include <string>

#include "manipulation/manipulation_plan.h"

namespace refinery::detail {

/// Tool-frame pose: at `position`, the tool's `approach` axis (ArmInfo::approach_axis)
/// pointing horizontally along `yaw`. The tool axis that points up is z for an x approach
/// (a PR2 gripper: x forward, z up) and x for any other (a Panda hand approaching along z
/// has its x up, its fingers closing horizontally).
Pose horizontalToolPose(const Eigen::Vector3d& position, double yaw,
                        const Eigen::Vector3d& approach = Eigen::Vector3d::UnitX());

/// Tool-frame pose for a top grasp: at `position`, the `approach` axis pointing straight
/// down, and the axis that is up in a side grasp pointing horizontally along `yaw`.
Pose downwardToolPose(const Eigen::Vector3d& position, double yaw,
                      const Eigen::Vector3d& approach = Eigen::Vector3d::UnitX());

/// The robot's base as (x, y, theta), from the SRDF group "base".
Eigen::Vector3d basePose(const RobotState& state);
void setBasePose(RobotState& state, const Eigen::Vector3d& base);

/// Makes `world` match `state`: object poses, attachments, robot state, and the contacts
/// the state implies are fine — an object resting (not held) may touch the tables and other
/// resting objects (a tower), a held one the hand that holds it. Tracks what it attached in
/// `attached` (object -> link) so that it only changes what differs.
void syncWorld(CollisionWorld& world, std::map<std::string, std::string>& attached,
               const GeometricState& state, const std::vector<ArmInfo>& arms);

/// Allows or forbids contact between every hand link of `arm` and `object`.
void allowHand(CollisionWorld& world, const ArmInfo& arm, const std::string& object, bool allowed);
/// Allows or forbids contact between `object` and every table of the scene.
void allowTables(CollisionWorld& world, const Scene& scene, const std::string& object,
                 bool allowed);
/// Allows or forbids contact between `object` and what it stands on or is put on: every
/// table, and `support` (another object, for stacking) unless it is "".
void allowSupports(CollisionWorld& world, const Scene& scene, const std::string& object,
                   const std::string& support, bool allowed);
/// Contact allowed between `object` and every hand link of `arm` while it lives, forbidden
/// again on every way out of its scope (a straight piece that touches the object on purpose).
class HandContactScope {
 public:
  HandContactScope(CollisionWorld& world, const ArmInfo& arm, std::string object)
      : world_(world), arm_(arm), object_(std::move(object)) {
    allowHand(world_, arm_, object_, true);
  }
  ~HandContactScope() { allowHand(world_, arm_, object_, false); }
  HandContactScope(const HandContactScope&) = delete;
  HandContactScope& operator=(const HandContactScope&) = delete;

 private:
  CollisionWorld& world_;
  const ArmInfo& arm_;
  std::string object_;
};

/// Contact allowed between `object` and its supports (allowSupports) while it lives,
/// forbidden again on every way out of its scope (a lift off them, a place onto them).
class SupportContactScope {
 public:
  SupportContactScope(CollisionWorld& world, const Scene& scene, std::string object,
                      std::string support)
      : world_(world), scene_(scene), object_(std::move(object)), support_(std::move(support)) {
    allowSupports(world_, scene_, object_, support_, true);
  }
  ~SupportContactScope() { allowSupports(world_, scene_, object_, support_, false); }
  SupportContactScope(const SupportContactScope&) = delete;
  SupportContactScope& operator=(const SupportContactScope&) = delete;

 private:
  CollisionWorld& world_;
  const Scene& scene_;
  std::string object_;
  std::string support_;
};

/// The movable object `object` stands on in `state` ("" when none: on a table, or held).
std::string supportOf(const SceneState& state, const std::string& object);

/// Checks `state` with `group` moved along the straight segment from `from` to `to`, at
/// most `step` apart (max-norm). Returns the first colliding report, or nothing. Adds the
/// states it checked to `*checks` when given.
std::optional<CollisionReport> checkSegment(CollisionWorld& world, RobotState state,
                                            const JointGroup& group, const Eigen::VectorXd& from,
                                            const Eigen::VectorXd& to, double step,
                                            std::size_t* checks = nullptr);

}  // namespace refinery::detail
