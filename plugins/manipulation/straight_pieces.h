#pragma once
// The straight pieces of a grasp or a putdown (approach, lift, place, retreat): the tool
// frame on a straight line between two poses, as the arm's positions at waypoints along it.
// Private to this folder (operators.cpp): solving, checking and shifting them.

#include <initializer_list>
#include <optional>
#include <vector>

#include "manipulation/operators.h"

namespace refinery::detail {

/// The arm's positions at a straight piece's waypoints, the first where the arm starts.
using ArmPath = std::vector<Eigen::VectorXd>;

/// Solves the arm's IK along the straight line of its tool frame from `from_pose` (where
/// `from` holds it) to `to_pose`: at waypoints at most OperatorSettings::cartesian_step
/// apart (and 0.1 rad of turn), each seeded at the one before. The two ends' solutions alone
/// can lie half a radian apart on some joint for a 10 cm move of a seven-joint arm near its
/// reach (the real PR2 over a tower), and the joint-space line between them then sweeps the
/// elbow into the torso or the forearm into the table; along the waypoints the tool keeps to
/// its line. On success `to` holds the last waypoint's state and `path` every waypoint's arm
/// positions from `from`'s. Fails when a waypoint has no IK solution, or one that jumps (a
/// joint turning more than OperatorSettings::cartesian_max_jump from the waypoint before):
/// the line leaves the arm's reach or crosses a singularity. cartesian_step 0: one IK
/// solution at `to_pose`, seeded at `from`, the path the joint-space line to it.
bool solveStraightPiece(ManipulationResources& res, const ArmInfo& arm, const RobotState& from,
                        const Pose& from_pose, const Pose& to_pose, RobotState& to, ArmPath& path);

/// `path` in reverse order (a retreat along the place's own line).
ArmPath reversed(ArmPath path);

/// Checks a straight piece of `state`'s arm `group` along `path` and counts it, with its
/// collision checks, in `out`; the first collision found, if any.
std::optional<CollisionReport> checkPiece(ManipulationResources& res, OperatorResult& out,
                                          const RobotState& state, const JointGroup& group,
                                          const ArmPath& path);

/// The motion planner may end a transit whole turns of a continuous joint away from the
/// IK solution it was asked for (the same pose). Shifts the IK states and the straight
/// pieces that follow by the same turns so that the next piece starts exactly where the
/// transit ended (`reached`; the first state is the one it was asked for).
void continueFrom(const Eigen::VectorXd& reached, const JointGroup& group,
                  std::initializer_list<RobotState*> states, std::initializer_list<ArmPath*> paths);

}  // namespace refinery::detail
