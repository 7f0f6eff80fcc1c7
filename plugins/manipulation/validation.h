#pragma once
/// @file
/// Re-checks a refinement's trajectories densely in a collision world (typically of
/// another plugin than the one that planned them), with the same allowed contacts the
/// operators use: the hand may touch the object it approaches, holds or releases; a
/// resting object its table; an object being lifted or placed the table (or the object it
/// stands on).

#include <string>
#include <vector>

#include "refinery/arms.h"
#include "refinery/collision_world.h"
#include "refinery/domain.h"
#include "refinery/geometric_state.h"

namespace refinery {

/// `world` must already hold the scene's bodies (populateCollisionWorld of the initial state).
TrajectoryValidation validateTrajectories(const std::vector<Trajectory>& trajectories,
                                          CollisionWorld& world, const std::vector<ArmInfo>& arms,
                                          double step = 0.01);

}  // namespace refinery
