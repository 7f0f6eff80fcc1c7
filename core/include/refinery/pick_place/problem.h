#pragma once
/// @file
/// A pick-and-place TAMP problem: a scene, the object to move and the region to put it
/// in, and whether the robot may move its base. Made by the scenario generators of the
/// paper's Section VI (scenarios.h) or read from a scene file.

#include <memory>
#include <string>
#include <vector>

#include "refinery/scene.h"

namespace refinery {

struct PickPlaceProblem {
  std::shared_ptr<const Scene> scene;
  std::string target_object = "can1";  ///< the object to move
  std::string goal_region = "target";  ///< where it must end up
  /// When false the robot stays where it starts (scenarios 1–4) and must reach everything
  /// from there; when true the plan moves the base (scenario 5).
  bool base_motion = false;
  /// Regions other objects may be put in when they are in the way (the goal is never one).
  std::vector<std::string> stash_regions;
  std::string description;  ///< for people, e.g. "scenario 2 (2 obstructions), seed 7"
};

}  // namespace refinery
