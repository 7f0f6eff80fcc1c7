#pragma once
// The "ompl" MotionPlanner: one OMPL geometric planner per call, on the group's state space
// (group_space.h), with collision checks through the CollisionWorld it is given.

#include "ompl_settings.h"
#include "refinery/motion_planner.h"
#include "refinery/rng.h"

namespace refinery::detail {

class OmplMotionPlanner final : public MotionPlanner {
 public:
  explicit OmplMotionPlanner(OmplSettings settings);

  /// The k-th call of an instance draws its seeds from the k-th number of Rng(seed), so a
  /// sequence of calls replays exactly under the same settings and seed (see the factory's
  /// notes for what OMPL itself keeps from being reproducible).
  MotionPlanResult plan(const MotionRequest& request, CollisionWorld& world,
                        Deadline deadline) override;

  const OmplSettings& settings() const { return settings_; }

 private:
  OmplSettings settings_;
  /// settings_ with base_resolution as the resolution: what a planar base group plans with.
  OmplSettings base_settings_;
  Rng call_seeds_;
};

}  // namespace refinery::detail
