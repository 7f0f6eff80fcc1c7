#pragma once
// What the MoveIt scene and request readers share: strict readers of a message's fields,
// points and quaternions in both of the forms MoveIt's YAML takes, and a JointState.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include "refinery/config.h"
#include "refinery/geometry.h"
#include "refinery/moveit_yaml.h"

namespace refinery::moveit_detail {

/// A reader of the message at `node` whose `ignored` fields are accepted unread.
ConfigReader message(const YAML::Node& node, const std::string& file, const std::string& key_path,
                     const std::vector<std::string>& ignored);

/// The items of the list at `key` (none when absent); a ConfigError when it is not a list.
std::vector<YAML::Node> listAt(ConfigReader& reader, const std::string& key);

/// Refuses a field that is present and not empty (a list, a mapping, a string or `false`):
/// "`key` is not supported (what)".
void refuseIfSet(ConfigReader& reader, const std::string& key, const std::string& what);

/// A point: [x, y, z] or {x:, y:, z:}.
Eigen::Vector3d readPoint(const YAML::Node& node, const std::string& file,
                          const std::string& key_path);
/// A unit quaternion: [x, y, z, w] or {x:, y:, z:, w:}, normalised.
Eigen::Quaterniond readQuaternion(const YAML::Node& node, const std::string& file,
                                  const std::string& key_path);
/// A geometry_msgs/Pose ({position, orientation}; both optional, identity by default).
Pose readPose(const YAML::Node& node, const std::string& file, const std::string& key_path);
/// A geometry_msgs/Transform ({translation, rotation}).
Pose readTransform(const YAML::Node& node, const std::string& file, const std::string& key_path);

/// A moveit_msgs/RobotState's joint values (joint_state.name and .position); its
/// multi-DOF and attached parts must be empty. `robot` (may be null) checks the names.
JointValues readRobotState(const YAML::Node& node, const std::string& file,
                           const std::string& key_path, const RobotModel* robot);

}  // namespace refinery::moveit_detail
