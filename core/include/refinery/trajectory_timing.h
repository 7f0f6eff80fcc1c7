#pragma once
/// @file
/// Time stamps for the final trajectories of a run: the limits of a robot's variables
/// (velocities from the URDF, the rest from the run config's `timing:`), and the timing of a
/// Trajectory under them (time_parameterization.h). Every trajectory's times start at 0:
/// the pieces of a plan run one after another, each from rest to rest.

#include <string>
#include <vector>

#include "refinery/geometric_state.h"
#include "refinery/robot_model.h"
#include "refinery/run_config.h"
#include "refinery/time_parameterization.h"

namespace refinery {

/// The limits of every variable of `robot`, in its variable order: the URDF's velocity,
/// else `timing.velocity` (linear for translations, angular for angles); `timing`'s
/// acceleration; a `timing.joints` entry replaces both for its joint's variables (or its
/// variable). Nothing wraps: the trajectories' waypoints are unwrapped and their segments
/// were validated as plain linear interpolation, which is what is timed. Throws ConfigError, at
/// the entry, for a name the robot has neither as a joint nor as a variable, for a joint
/// that does not move (fixed or mimic), and for a velocity above the URDF's.
MotionLimits robotTimingLimits(const RobotModel& robot, const TimingSettings& timing);

/// The limits of the variables `names` (a Trajectory's joint_names) out of the robot's.
/// Throws Error for a name that is not a variable of `robot`.
MotionLimits limitsOf(const MotionLimits& robot_limits, const RobotModel& robot,
                      const std::vector<std::string>& names);

/// Sets `trajectory.times` from its waypoints under `robot_limits` (robotTimingLimits).
void timeTrajectory(Trajectory& trajectory, const RobotModel& robot,
                    const MotionLimits& robot_limits);

}  // namespace refinery
