// The names the config's `features:` list may use.
#include "features/feature.h"

namespace refinery::learned {

const std::vector<FeatureEntry>& featureTable() {
  static const std::vector<FeatureEntry> table{
      {"target_distance", "distance to the target / farthest corner of the bounds, [0, 1]",
       &makeTargetDistance},
      {"obstruction_distance", "exp(-clearance to the nearest obstruction / scale), [0, 1]",
       &makeObstructionDistance},
      {"obstruction_approach", "cosine of target->sample and target->obstructions, [-1, 1]",
       &makeObstructionApproach},
      {"height", "height above the target / half the bounds' height, [-1, 1]", &makeHeight},
      {"rbf", "k^dim Gaussian bumps on a grid over the bounds, (0, 1]", &makeRbf},
      {"putdown_alignment",
       "grasps: cosine with the plan's putdown approach, [-1, 1]",
       &makePutdownAlignment,
       {"object", "arm", "grasp", "place"}},
      {"grasp_alignment",
       "putdowns: cosine with the plan's grasp approach, [-1, 1]",
       &makeGraspAlignment,
       {"object", "arm", "grasp", "place"}},
      {"base_alignment",
       "cosine of the approach with base->target, [-1, 1]",
       &makeBaseAlignment,
       {"base"}},
  };
  return table;
}

}  // namespace refinery::learned
