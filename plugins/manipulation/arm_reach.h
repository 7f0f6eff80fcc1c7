#pragma once
/// @file
/// How far an arm reaches, from the robot model alone: where its shoulder (the chain's first
/// moving joint) is with the robot as the generated scenarios start it, and the length of
/// the arm stretched out: the joint offsets from the shoulder to the tool frame added up
/// when some state lines them up (the PR2's arm, straight at zero), else the farthest the
/// tool frame gets from the shoulder in a deterministic search of the chain's joint values
/// (the Panda's elbow offsets do not line up: 0.95 m, not their sum's 1.09).
/// The scenario generators' `layout: reach` places the table from it (scenarios.h).

#include <vector>

#include <Eigen/Core>

#include "refinery/arms.h"
#include "refinery/robot_state.h"

namespace refinery {

struct ArmReach {
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  ///< in the robot's root frame
  double length = 0.0;  ///< shoulder to tool frame, stretched out (m)
};

/// The reach of `arm` with the robot in `state` (its base at the origin). Throws Error for
/// an arm whose chain has no moving joint.
ArmReach armReach(const RobotState& state, const ArmInfo& arm);

/// How far ahead of the robot's origin (along +x of its root) the arms reach a point
/// `height` above the floor with `fraction` of their stretched length (the shortest arm,
/// the rearmost shoulder, the largest height difference of `reaches`); 0 when they do not.
double reachAhead(const std::vector<ArmReach>& reaches, double height, double fraction);

}  // namespace refinery
