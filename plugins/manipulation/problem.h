#pragma once
/// @file
/// A pick-and-place problem: a scene, the placements its goal asks for (one or several
/// objects, each into its region), the regions other objects may be put in when they are
/// in the way, and what the robot reaches from where it starts. Made by the scenario
/// generators of the paper's Sec. VI (scenarios.h) or read from a scene file.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "refinery/scene.h"

namespace refinery {

/// One conjunct of the goal: `object` ends up in `region`.
struct Placement {
  std::string object;
  std::string region;
};

struct ManipulationProblem {
  std::shared_ptr<const Scene> scene;
  std::vector<Placement> goal{{"can1", "target"}};
  /// Objects the goal involves beyond its placements (e.g. the blocks of a tower, in the
  /// stack domain): reach treats them as goal targets.
  std::vector<std::string> goal_bodies;
  /// Regions other objects may be put in when they are in the way (no goal region is one).
  std::vector<std::string> stash_regions;
  /// The robot has no base group, so the PDDL problem has no base poses at all and the
  /// domain is the fixed-base one (pick_place_fixed_base.pddl). Set by reach.h.
  bool fixed_base = false;
  /// Which arms reach each object and region from the start (an empty set: none; a target
  /// missing: reach was not decided). The PDDL states `(reaches bp_start ARM TARGET)` for
  /// these only.
  std::map<std::string, std::set<std::string>> arms_reaching;
  /// The objects and regions that some collision-free base pose near them lets an arm
  /// reach (robots with a base group only): each gets a base pose bp_<target>, from which
  /// every arm may try it. Whether the base moves there is the task planner's choice.
  std::set<std::string> base_targets;
  /// Why a target is offered to no arm from anywhere (reach.h), for explanations of a
  /// plan that does not exist: target -> "no arm reaches it from the start or from any
  /// base pose within 0.50 m of it".
  std::map<std::string, std::string> unreachable;
  std::string description;  ///< for people, e.g. "2 obstruction(s), seed 7"

  /// Where the goal places `object` ("" when it places it nowhere).
  std::string goalRegionOf(const std::string& object) const;
  bool isGoalRegion(const std::string& region) const;
  /// The regions the PDDL problem names as locations: the goal's, each once, in the goal's
  /// order, then the stash regions.
  std::vector<std::string> locations() const;
  /// Whether some arm reaches `target` from the start (arms_reaching).
  bool reachedFromStart(const std::string& target) const;
  /// Whether a base pose bp_<target> is offered (base_targets).
  bool hasBaseTarget(const std::string& target) const { return base_targets.count(target) != 0; }
};

}  // namespace refinery
