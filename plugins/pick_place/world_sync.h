#pragma once
// Internal helpers of the pick-place operators: keeping the collision world in step with
// a GeometricState, base poses, and collision checks along straight joint-space segments.

#include <map>
#include <optional>
#include <string>

#include "pick_place/pick_place_refinement.h"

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
