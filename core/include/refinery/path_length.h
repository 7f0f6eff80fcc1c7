#pragma once
/// @file
/// How long a trajectory's path is, against the shortest it could be: the measure of path
/// quality `run --json` and the bench's runs.jsonl report for every piece of motion.

#include "refinery/geometric_state.h"
#include "refinery/robot_model.h"

namespace refinery {

struct PathLength {
  /// Along the waypoints: metres of (x, y) travel for a planar base; otherwise the
  /// joint-space length in the group's variables (radians for revolute joints; continuous
  /// joints the short way round, as the planners interpolate them).
  double length = 0.0;
  /// The lower bound: the same measure straight from the first waypoint to the last.
  double straight = 0.0;
  /// A planar base's turning, radians (the sum of |dtheta|); 0 for other groups.
  double rotation = 0.0;
  bool planar_base = false;  ///< the group is a planar joint's (x, y, theta)

  /// length / straight; 1 when both are (nearly) zero, infinity for a detour that comes
  /// back to where it started.
  double ratio() const;
};

/// Throws ModelError for a group the model does not have.
PathLength pathLength(const Trajectory& trajectory, const RobotModel& model);

}  // namespace refinery
