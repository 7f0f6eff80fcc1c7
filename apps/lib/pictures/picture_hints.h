#pragma once
// What a picture highlights: the problem's goal objects and regions, and its spare regions.
// Read off the problem's PDDL goal and the scene, so that no domain has to say it: a goal
// atom's arguments that are movable bodies of the scene are goal objects, those that are
// regions goal regions, and the regions the problem offers (its objects) but no goal
// names are spare (e.g. stash spots).

#include <string>
#include <vector>

#include "refinery/pddl/ast.h"
#include "refinery/scene.h"

namespace refinery::app {

struct PictureHints {
  std::vector<std::string> goal_objects;   ///< drawn highlighted
  std::vector<std::string> goal_regions;   ///< drawn in full colour
  std::vector<std::string> spare_regions;  ///< drawn lighter (e.g. stash spots)
};

/// The hints of `problem` (a domain's pddlProblem()) in `scene`, spelled as the scene spells
/// its names (PDDL folds case).
PictureHints pictureHintsOf(const pddl::Problem& problem, const Scene& scene);

}  // namespace refinery::app
