#pragma once
/// @file
/// Re-checks a refinement's trajectories densely in a collision world (typically of
/// another plugin than the one that planned them), with the same allowed contacts the
/// operators use: the hand may touch the object it approaches, holds or releases; a
/// resting object its table; an object being lifted or placed the table.

#include <string>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/pick_place/geometric_state.h"
#include "refinery/pick_place/symbols.h"

namespace refinery {

struct TrajectoryValidation {
  bool valid = true;
  std::size_t states_checked = 0;
  std::string first_failure;  ///< "(grasp ...) transit waypoint 3: l_forearm_link ~ can2"
};

/// `world` must already hold the scene's bodies (populateCollisionWorld of the initial state).
TrajectoryValidation validateTrajectories(const std::vector<Trajectory>& trajectories,
                                          CollisionWorld& world, const std::vector<ArmInfo>& arms,
                                          double step = 0.01);

}  // namespace refinery
