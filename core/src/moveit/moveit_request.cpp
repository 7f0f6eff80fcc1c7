// Reading a moveit_msgs/MotionPlanRequest YAML: group, start state and joint goal
// (moveit_yaml.h).
#include <cmath>
#include <set>

#include "moveit_read.h"
#include "refinery/error.h"
#include "refinery/robot_model.h"

namespace refinery {

using moveit_detail::listAt;
using moveit_detail::message;
using moveit_detail::refuseIfSet;

namespace {

JointValues readJointGoal(ConfigReader& request, const RobotModel* robot) {
  const auto sets = listAt(request, "goal_constraints");
  if (sets.empty()) request.failAt("goal_constraints", "needs one set of joint constraints");
  if (sets.size() > 1) {
    request.failAt("goal_constraints",
                   "only one goal is supported, got " + std::to_string(sets.size()));
  }
  ConfigReader goal =
      message(sets[0], request.file(), request.qualified("goal_constraints") + "[0]", {"name"});
  refuseIfSet(goal, "position_constraints", "give the goal as joint constraints");
  refuseIfSet(goal, "orientation_constraints", "give the goal as joint constraints");
  refuseIfSet(goal, "visibility_constraints", "give the goal as joint constraints");
  const auto constraints = listAt(goal, "joint_constraints");
  if (constraints.empty()) goal.failAt("joint_constraints", "the goal names no joint");
  JointValues out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    ConfigReader c = message(constraints[i], request.file(),
                             goal.qualified("joint_constraints") + "[" + std::to_string(i) + "]",
                             {"tolerance_above", "tolerance_below", "weight"});
    const std::string joint = c.require<std::string>("joint_name");
    const double position = c.require<double>("position");
    if (!std::isfinite(position)) c.failAt("position", "must be finite");
    if (robot != nullptr && robot->variableIndex(joint) < 0)
      c.failAt("joint_name", "robot '" + robot->name() + "' has no joint '" + joint + "'");
    if (!seen.insert(joint).second) c.failAt("joint_name", "joint '" + joint + "' twice");
    c.finish();
    out.emplace_back(joint, position);
  }
  goal.finish();
  return out;
}

}  // namespace

MoveItRequest readMoveItRequest(const YAML::Node& root, const std::string& file,
                                const RobotModel* robot) {
  ConfigReader request = message(
      root, file, "",
      {"workspace_parameters", "pipeline_id", "num_planning_attempts",
       "max_velocity_scaling_factor", "max_acceleration_scaling_factor",
       "cartesian_speed_end_effector_link", "max_cartesian_speed", "reference_trajectories"});
  MoveItRequest out;
  out.group_name = request.require<std::string>("group_name");
  out.planner_id = request.get<std::string>("planner_id", "");
  out.allowed_planning_time = request.getPositive("allowed_planning_time", 0.0, true);
  if (request.has("start_state"))
    out.start_joints =
        moveit_detail::readRobotState(request.child("start_state"), file, "start_state", robot);
  else
    request.allow("start_state");
  out.goal_location = nodeLocation(file, request.child("goal_constraints"));
  out.goal_joints = readJointGoal(request, robot);
  if (request.has("path_constraints")) {
    ConfigReader path =
        message(request.child("path_constraints"), file, "path_constraints", {"name"});
    for (const char* key : {"joint_constraints", "position_constraints", "orientation_constraints",
                            "visibility_constraints"})
      refuseIfSet(path, key, "path constraints");
    path.finish();
  } else {
    request.allow("path_constraints");
  }
  if (request.has("trajectory_constraints")) {
    ConfigReader trajectory =
        message(request.child("trajectory_constraints"), file, "trajectory_constraints", {});
    refuseIfSet(trajectory, "constraints", "trajectory constraints");
    trajectory.finish();
  } else {
    request.allow("trajectory_constraints");
  }
  request.finish();
  return out;
}

MoveItRequest loadMoveItRequest(const std::filesystem::path& file, const RobotModel* robot) {
  return readMoveItRequest(loadYamlFile(file), file.string(), robot);
}

}  // namespace refinery
