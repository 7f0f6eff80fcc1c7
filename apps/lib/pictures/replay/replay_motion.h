#pragma once
/// @file
/// The run's final trajectories as frames for the browser replay: every drawn link's and
/// every movable object's world pose at evenly spaced times, the pieces one after another
/// in plan order (each piece's own times, trajectory_timing.h), the objects following the
/// links they are attached to. Forward kinematics happens here, in C++, so that the page
/// only interpolates between frames; the poses are exact at every frame.

#include <string>
#include <vector>

#include "refinery/pipeline.h"
#include "refinery/robot_model.h"
#include "refinery/time_parameterization.h"

namespace refinery::app::detail::replay {

/// One plan step (operator) of the replay: its trajectories' time span.
struct ReplayStep {
  std::string action;
  double start = 0.0;
  double end = 0.0;
};

struct ReplayFrames {
  std::vector<double> times;         ///< seconds from the start, non-decreasing
  std::vector<std::string> objects;  ///< movable objects, in scene order
  std::vector<float> link_poses;     ///< per frame, per drawn link: poseArray (7 floats)
  std::vector<float> object_poses;   ///< per frame, per object: poseArray (7 floats)
  std::vector<ReplayStep> steps;     ///< in plan order
};

/// Samples the run every `dt` seconds (and at each piece's end). An unsolved run, or one
/// without trajectories, gives the one frame of its start state. `links` are RobotModel link
/// indices; `limits` are the robot's timing limits (robotTimingLimits), which timed the
/// trajectories.
ReplayFrames sampleFrames(const RunOutcome& outcome, const RobotModel& robot,
                          const std::vector<int>& links, const MotionLimits& limits,
                          double dt = 0.05);

}  // namespace refinery::app::detail::replay
