#pragma once
/// @file
/// Generating an SRDF's disable_collisions by sampling, as MoveIt's setup assistant does:
/// link pairs that are adjacent, in collision at the default state, in collision in every
/// sampled state, or never in collision over the sampled states are not worth checking.

#include <cstddef>
#include <vector>

#include "refinery/srdf.h"

namespace refinery {

class CollisionWorld;
class RobotModel;
class Rng;

struct DisabledPairCounts {
  std::size_t adjacent = 0;
  std::size_t in_default = 0;
  std::size_t always = 0;
  std::size_t never = 0;
};

/// Samples `samples` states uniformly within the variable limits (unbounded translations
/// stay at their default) and classifies every pair of links with collision geometry.
/// `world` must hold `model`'s links and no objects; pairs the model already ignores
/// (an SRDF's disable_collisions) are re-enabled in it for the run and ignored again after,
/// so load the model with RobotLoadOptions::use_srdf_disabled_collisions = false for a clean
/// start. Reasons: "Adjacent", "Default", "Always", "Never". Sorted by reason, then names.
std::vector<SrdfDisabledPair> generateDisabledPairs(const RobotModel& model, CollisionWorld& world,
                                                    std::size_t samples, Rng& rng,
                                                    DisabledPairCounts* counts = nullptr);

/// The model's SRDF (or a new one named after the robot) with its disable_collisions
/// replaced by `pairs`, ready for writeSrdf().
SrdfDocument srdfWithDisabledPairs(const RobotModel& model,
                                   const std::vector<SrdfDisabledPair>& pairs);

}  // namespace refinery
