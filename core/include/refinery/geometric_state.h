#pragma once
/// @file
/// The geometric state between two operators of a plan: where the robot is and where the
/// objects are (and which are held).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace refinery {

struct GeometricState {
  RobotState robot;
  SceneState scene;
};

/// One piece of the final motion: the joint group that moves and its waypoints.
struct Trajectory {
  std::string
      action;  ///< the operator it belongs to, e.g. "(grasp left can1 gp_can1_left bp_start)"
  std::string phase;  ///< "transit", "approach", "lift", "retreat", "base"
  std::string group;
  std::vector<std::string> joint_names;
  std::vector<Eigen::VectorXd> waypoints;
  /// Seconds from the piece's start at each waypoint, aligned with `waypoints` (empty:
  /// untimed). The Pipeline times every final trajectory (trajectory_timing.h): at rest at
  /// both ends and at every corner, within the robot's velocity and acceleration limits.
  std::vector<double> times;
  /// Objects attached to robot links while this piece runs (object -> link).
  std::vector<std::pair<std::string, std::string>> attached;
  /// The object the piece handles ("" for base motion): the hand may touch it while
  /// approaching and retreating, and it may touch the table while lifted or placed.
  std::string object;
  /// The arm (its SRDF group) that handles it.
  std::string arm_group;
  /// The object the handled one leaves (lift) or is put onto (place), where that is not a
  /// table: they may touch during this piece. "" when none.
  std::string support;
  /// The whole state when the piece starts (to replay it in another collision world).
  std::shared_ptr<const GeometricState> start;
};

}  // namespace refinery
