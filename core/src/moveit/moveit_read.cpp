#include "moveit_read.h"

#include <cmath>

#include "refinery/error.h"
#include "refinery/robot_model.h"

namespace refinery::moveit_detail {

namespace {

[[noreturn]] void failAtNode(const std::string& file, const YAML::Node& node,
                             const std::string& key_path, const std::string& message) {
  throw ConfigError(nodeLocation(file, node) + ": " + key_path + ": " + message);
}

double number(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  double value = 0.0;
  try {
    if (!node.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    failAtNode(file, node, key_path, "expected a number");
  }
  if (!std::isfinite(value)) failAtNode(file, node, key_path, "must be finite");
  return value;
}

/// The n numbers of a list, or of the mapping's `names` (absent ones 0, as ROS reads them).
std::vector<double> components(const YAML::Node& node, const std::string& file,
                               const std::string& key_path, const std::vector<std::string>& names) {
  std::vector<double> out;
  if (node.IsSequence()) {
    if (node.size() != names.size()) {
      failAtNode(file, node, key_path,
                 "expected " + std::to_string(names.size()) + " numbers, got " +
                     std::to_string(node.size()));
    }
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back(number(node[i], file, key_path + "[" + std::to_string(i) + "]"));
    return out;
  }
  if (!node.IsMap()) {
    std::string form;
    for (const auto& n : names) form += (form.empty() ? "" : ", ") + n;
    failAtNode(file, node, key_path, "expected a list [" + form + "] or a mapping of " + form);
  }
  ConfigReader reader(node, file, key_path);
  for (const auto& n : names) {
    reader.allow(n);
    const YAML::Node value = node[n];
    out.push_back(value.IsDefined() && !value.IsNull() ? number(value, file, reader.qualified(n))
                                                       : 0.0);
  }
  reader.finish();
  return out;
}

}  // namespace

ConfigReader message(const YAML::Node& node, const std::string& file, const std::string& key_path,
                     const std::vector<std::string>& ignored) {
  ConfigReader reader(node, file, key_path);
  for (const auto& key : ignored) reader.allow(key);
  return reader;
}

std::vector<YAML::Node> listAt(ConfigReader& reader, const std::string& key) {
  const YAML::Node node = reader.child(key);
  std::vector<YAML::Node> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsSequence()) reader.failAt(key, "expected a list");
  for (const auto& item : node) out.push_back(item);
  return out;
}

void refuseIfSet(ConfigReader& reader, const std::string& key, const std::string& what) {
  const YAML::Node node = reader.child(key);
  if (!node.IsDefined() || node.IsNull()) return;
  const bool empty =
      (node.IsSequence() || node.IsMap()) ? node.size() == 0 : node.as<std::string>("").empty();
  if (!empty) reader.failAt(key, "is not supported (" + what + ")");
}

Eigen::Vector3d readPoint(const YAML::Node& node, const std::string& file,
                          const std::string& key_path) {
  const auto v = components(node, file, key_path, {"x", "y", "z"});
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond readQuaternion(const YAML::Node& node, const std::string& file,
                                  const std::string& key_path) {
  const auto v = components(node, file, key_path, {"x", "y", "z", "w"});
  Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
  const double norm = q.norm();
  if (norm < 1e-9) failAtNode(file, node, key_path, "a zero quaternion is no orientation");
  q.coeffs() /= norm;
  return q;
}

namespace {

Pose poseOf(const YAML::Node& node, const std::string& file, const std::string& key_path,
            const char* position_key, const char* orientation_key) {
  ConfigReader reader(node, file, key_path);
  Pose pose = Pose::Identity();
  if (reader.has(position_key))
    pose.translation() =
        readPoint(reader.child(position_key), file, reader.qualified(position_key));
  else
    reader.allow(position_key);
  if (reader.has(orientation_key))
    pose.linear() =
        readQuaternion(reader.child(orientation_key), file, reader.qualified(orientation_key))
            .toRotationMatrix();
  else
    reader.allow(orientation_key);
  reader.finish();
  return pose;
}

}  // namespace

Pose readPose(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  return poseOf(node, file, key_path, "position", "orientation");
}

Pose readTransform(const YAML::Node& node, const std::string& file, const std::string& key_path) {
  return poseOf(node, file, key_path, "translation", "rotation");
}

JointValues readRobotState(const YAML::Node& node, const std::string& file,
                           const std::string& key_path, const RobotModel* robot) {
  ConfigReader state = message(node, file, key_path, {"is_diff"});
  refuseIfSet(state, "attached_collision_objects", "objects attached to the robot");
  JointValues out;
  if (state.has("multi_dof_joint_state")) {
    // MotionBenchMaker's files name the fixed virtual joint at the identity: that says
    // nothing. Any other multi-DOF value would move the robot's root.
    const std::string key = state.qualified("multi_dof_joint_state");
    ConfigReader multi = message(state.child("multi_dof_joint_state"), file, key,
                                 {"header", "joint_names", "twist", "wrench"});
    const auto transforms = listAt(multi, "transforms");
    for (std::size_t i = 0; i < transforms.size(); ++i) {
      const std::string at = multi.qualified("transforms") + "[" + std::to_string(i) + "]";
      const Pose pose = readTransform(transforms[i], file, at);
      if (!pose.isApprox(Pose::Identity(), 1e-9)) {
        throw ConfigError(nodeLocation(file, transforms[i]) + ": " + at +
                          ": multi-DOF joint values other than the identity are not supported");
      }
    }
    multi.finish();
  } else {
    state.allow("multi_dof_joint_state");
  }
  if (state.has("joint_state")) {
    ConfigReader joints = message(state.child("joint_state"), file, state.qualified("joint_state"),
                                  {"header", "velocity", "effort"});
    const auto names = joints.get<std::vector<std::string>>("name", {});
    const auto positions = joints.get<std::vector<double>>("position", {});
    if (names.size() != positions.size()) {
      joints.failAt("position", std::to_string(positions.size()) + " positions for " +
                                    std::to_string(names.size()) + " names");
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!std::isfinite(positions[i])) joints.failAt("position", "must be finite");
      if (robot != nullptr && robot->variableIndex(names[i]) < 0) {
        // A mimic joint follows its leader, a fixed one has no value: MoveIt may list them.
        if (robot->jointIndex(names[i]) >= 0) continue;
        joints.failAt("name", "robot '" + robot->name() + "' has no joint '" + names[i] + "'");
      }
      out.emplace_back(names[i], positions[i]);
    }
    joints.finish();
  } else {
    state.allow("joint_state");
  }
  state.finish();
  return out;
}

}  // namespace refinery::moveit_detail
