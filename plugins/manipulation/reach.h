#pragma once
/// @file
/// What the robot reaches, decided from the model and the scene instead of a flag: for
/// every object and region of a pick-place problem, which arms reach it from the robot's
/// start (an IK solution for the tool frame at its centre, at one of several headings),
/// and, for a robot with a base group, whether some collision-free base pose near it lets
/// an arm reach it (then it gets a base pose bp_<target>). These are facts for the task
/// planner, which chooses whether the base moves; reach prunes only what no base pose
/// reaches. A goal target so pruned (walled in, or out of a fixed-base robot's reach) is
/// reported at once, by name; another target so pruned is offered to no arm.

#include <map>
#include <string>
#include <vector>

#include "manipulation/problem.h"
#include "refinery/arms.h"
#include "refinery/collision_world.h"
#include "refinery/geometric_state.h"
#include "refinery/inverse_kinematics.h"

namespace refinery {

struct ReachCheck {
  const std::vector<ArmInfo>* arms = nullptr;
  const std::map<std::string, IkSolver>* ik = nullptr;  ///< by arm group
  double base_half_square = 0.5;  ///< base poses are tried in this square around a target
  int base_grid = 7;              ///< per side of the square
  int yaws = 8;                   ///< hand headings tried at a target
};

/// Sets problem.arms_reaching, base_targets, unreachable and fixed_base. `world` holds the
/// scene.
/// Throws ConfigError (naming `where`, the target and why) for a goal target out of reach
/// from the start when the robot cannot move its base, or out of reach from anywhere.
void decideReach(ManipulationProblem& problem, const GeometricState& initial, CollisionWorld& world,
                 const ReachCheck& check, const std::string& where);

}  // namespace refinery
