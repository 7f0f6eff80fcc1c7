// The limits a robot's trajectories are timed under, and the timing of one Trajectory.
#include "refinery/trajectory_timing.h"

#include <cmath>

#include <fmt/format.h>

#include "refinery/error.h"

namespace refinery {

namespace {

/// Whether a variable is an angle (rad: revolute, continuous, a planar joint's theta) or a
/// length (m).
bool isAngular(const RobotModel& robot, int variable) {
  const RobotJoint& joint = robot.joints()[static_cast<std::size_t>(robot.variableJoint(variable))];
  switch (joint.type) {
    case JointType::Revolute:
    case JointType::Continuous: return true;
    case JointType::Planar: return variable - joint.first_variable == 2;
    default: return false;
  }
}

/// The variables a `timing.joints` name stands for: all of a joint's, or one variable.
std::vector<int> variablesNamed(const RobotModel& robot, const std::string& name,
                                const std::string& where) {
  const int joint = robot.jointIndex(name);
  if (joint >= 0) {
    const RobotJoint& j = robot.joints()[static_cast<std::size_t>(joint)];
    if (j.variable_count == 0)
      throw ConfigError(where + ": joint '" + name +
                        "' does not move on its own (fixed or mimic): it has no limits to set");
    std::vector<int> out;
    for (int k = 0; k < j.variable_count; ++k) out.push_back(j.first_variable + k);
    return out;
  }
  const int variable = robot.variableIndex(name);
  if (variable >= 0) return {variable};
  throw ConfigError(where + ": robot '" + robot.name() + "' has no joint or variable '" + name +
                    "'");
}

}  // namespace

MotionLimits robotTimingLimits(const RobotModel& robot, const TimingSettings& timing) {
  MotionLimits out;
  out.names = robot.variableNames();
  for (int v = 0; v < robot.variableCount(); ++v) {
    const bool angular = isAngular(robot, v);
    const double urdf = robot.variableLimits()[static_cast<std::size_t>(v)].max_velocity;
    out.max_velocity.push_back(std::isfinite(urdf) ? urdf
                               : angular           ? timing.velocity_angular
                                                   : timing.velocity_linear);
    out.max_acceleration.push_back(angular ? timing.acceleration_angular
                                           : timing.acceleration_linear);
    // Refinery's trajectories never wrap: the OMPL plugin hands continuous joints back
    // unwrapped (each step the short way), and straight pieces and their validation
    // interpolate linearly. The plain difference is therefore the motion that was checked,
    // even where a straight piece turns a continuous joint by more than half a turn.
    out.wraps.push_back(false);
  }
  for (const auto& [name, entry] : timing.joints) {
    for (int v : variablesNamed(robot, name, entry.where)) {
      const auto k = static_cast<std::size_t>(v);
      if (entry.velocity > 0.0) {
        const double urdf = robot.variableLimits()[k].max_velocity;
        if (entry.velocity > urdf)
          throw ConfigError(fmt::format(
              "{}.velocity: {} exceeds the URDF's limit {} of '{}' (timing may lower a URDF "
              "limit, not raise it)",
              entry.where, entry.velocity, urdf, out.names[k]));
        out.max_velocity[k] = entry.velocity;
      }
      if (entry.acceleration > 0.0) out.max_acceleration[k] = entry.acceleration;
    }
  }
  out.check();
  return out;
}

MotionLimits limitsOf(const MotionLimits& robot_limits, const RobotModel& robot,
                      const std::vector<std::string>& names) {
  MotionLimits out;
  for (const auto& name : names) {
    const int v = robot.variableIndex(name);
    if (v < 0)
      throw Error("trajectory timing: robot '" + robot.name() + "' has no variable '" + name + "'");
    const auto k = static_cast<std::size_t>(v);
    out.names.push_back(name);
    out.max_velocity.push_back(robot_limits.max_velocity[k]);
    out.max_acceleration.push_back(robot_limits.max_acceleration[k]);
    out.wraps.push_back(robot_limits.wraps[k]);
  }
  return out;
}

void timeTrajectory(Trajectory& trajectory, const RobotModel& robot,
                    const MotionLimits& robot_limits) {
  const TimedPath path(trajectory.waypoints, limitsOf(robot_limits, robot, trajectory.joint_names));
  trajectory.times = path.times();
}

}  // namespace refinery
