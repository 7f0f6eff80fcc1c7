#pragma once
/// @file
/// MoveIt's scene and request files, as MoveIt (and MotionBenchMaker) write them as YAML:
/// a `moveit_msgs/PlanningScene` and a `moveit_msgs/MotionPlanRequest`. What is read:
///
/// * Scene: `world.collision_objects` (each `id`, `header.frame_id`, an optional object
///   `pose`, `primitives` with `primitive_poses` — box [x y z], sphere [r], cylinder
///   [height radius], by name or by shape_msgs' number 1, 2, 3 — and `meshes` with
///   `mesh_poses`, their `vertices` and `triangles`), `fixed_frame_transforms` (frames the
///   objects may name), `robot_state.joint_state` (the robot's state in the scene), `name`.
/// * Request: `group_name`, `start_state.joint_state`, `goal_constraints` (one set of
///   `joint_constraints`: the goal's joint values), `planner_id`, `allowed_planning_time`.
///
/// Positions are [x, y, z] or {x:, y:, z:}; orientations [x, y, z, w] or {x:, y:, z:, w:}
/// (normalised; a zero quaternion is an error). Every other field of those messages is
/// accepted and ignored when it is empty or says nothing here (headers' stamps, colours,
/// `is_diff`, workspace bounds, scaling factors); a field that would change the problem but
/// is not supported (attached objects, multi-DOF joint values other than the identity, planes,
/// octomaps, a cone, position or orientation goal constraints, path constraints) is a ConfigError
/// naming the file, the line and the key, as is an unknown key, a malformed value or a frame that
/// names nothing.
///
/// Frames: an object's `header.frame_id` is the planning frame when empty, `world`, or the
/// robot's root link (MoveIt's planning frame is its model frame); a `child_frame_id` of
/// `fixed_frame_transforms`; or a link of the robot, placed where the scene's robot state
/// puts it.

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/scene.h"

namespace refinery {

class RobotModel;

/// Joint values by name, in the order the file lists them (a robot's mimic and fixed joints,
/// which have no value of their own, are left out).
using JointValues = std::vector<std::pair<std::string, double>>;

struct MoveItScene {
  std::string name;  ///< the scene's `name` ("" when absent)
  /// The collision objects as fixed bodies, one per object (its shapes placed in it), and
  /// the robot state's joint values as the scene's robot init (`joints`).
  std::shared_ptr<const Scene> scene;
  JointValues robot_joints;
};

/// Reads a PlanningScene. `robot` resolves link frames and checks joint names (may be null:
/// then only the planning frame and fixed frames resolve, and joints are not checked).
MoveItScene readMoveItScene(const YAML::Node& root, const std::string& file,
                            const RobotModel* robot);
MoveItScene loadMoveItScene(const std::filesystem::path& file, const RobotModel* robot);

/// Whether a parsed YAML document looks like a PlanningScene (it has `world`,
/// `robot_state` or `fixed_frame_transforms` at its top), not a Refinery scene file.
bool isMoveItScene(const YAML::Node& root);

struct MoveItRequest {
  std::string group_name;
  std::string planner_id;            ///< "" when absent
  double allowed_planning_time = 0;  ///< seconds; 0 when absent
  JointValues start_joints;          ///< start_state.joint_state (may be empty)
  JointValues goal_joints;           ///< the goal's joint constraints' positions
  std::string goal_location;         ///< "file:line:col" of goal_constraints, for errors
};

/// Reads a MotionPlanRequest (`robot` checks joint names; may be null).
MoveItRequest readMoveItRequest(const YAML::Node& root, const std::string& file,
                                const RobotModel* robot);
MoveItRequest loadMoveItRequest(const std::filesystem::path& file, const RobotModel* robot);

}  // namespace refinery
