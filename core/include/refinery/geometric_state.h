#pragma once
/// @file
/// The geometric state between two operators of a plan: where the robot is and where the
/// objects are (and which are held).

#include <map>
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
  /// Which part of its step the piece is, in the domain's words ("transit", "approach",
  /// "lift", "retreat", "base", ...): a label the pictures colour by and the bench groups
  /// path lengths by.
  std::string phase;
  std::string group;
  std::vector<std::string> joint_names;
  std::vector<Eigen::VectorXd> waypoints;
  /// Seconds from the piece's start at each waypoint, aligned with `waypoints` (empty:
  /// untimed). The Pipeline times every final trajectory (trajectory_timing.h): at rest at
  /// both ends and at every corner, within the robot's velocity and acceleration limits.
  std::vector<double> times;
  /// Objects attached to robot links while this piece runs (object -> link).
  std::vector<std::pair<std::string, std::string>> attached;
  /// What the domain notes of the piece for itself, by key (the manipulation domains: the
  /// "object" it handles, the "arm_group" that handles it, the "support" it leaves or is
  /// put onto, for their re-validation). Core and the applications carry the notes and
  /// never read them.
  std::map<std::string, std::string> notes;
  /// notes[key], or "" when the domain noted none.
  const std::string& note(const std::string& key) const {
    static const std::string kNone;
    const auto it = notes.find(key);
    return it == notes.end() ? kNone : it->second;
  }
  /// The whole state when the piece starts (to replay it in another collision world).
  std::shared_ptr<const GeometricState> start;
};

}  // namespace refinery
