#pragma once
// The `baseline` sampler: the hand-coded, discretized distributions of the original system
// (Srivastava et al. 2014), as the paper's baseline uses them. What it proposes depends on
// the parameter type it serves:
//   grasp_pose*:   a fixed set of approaches around the object (every 360/n degrees, the
//                  robot's side first), at a fixed standoff, at a few heights; with
//                  top_grasps, four grasps from straight above;
//   putdown_pose*: approaches only from the four cardinal directions (-x, +y, -y, +x);
//   base_pose:     a fixed set of base positions around what the robot approaches: ten
//                  spots on a square (the paper's), or with base_headings n, n spots on
//                  the circle at base_distance.
// sample() draws uniformly from the set; enumerate() lists it, for backtracking.

#include <vector>

#include "refinery/parameter_sampler.h"

namespace refinery::baseline {

struct HandCodedSettings {
  int grasp_approaches = 8;
  double grasp_standoff = 0.10;
  std::vector<double> grasp_heights{0.0, 0.05};
  /// Also grasp from above (for domains with `grasps: [side, top]`): straight over the
  /// object at this height above its centre, the hand turned to four headings.
  bool top_grasps = false;
  double top_grasp_height = 0.15;
  double putdown_standoff = 0.10;
  double putdown_height = 0.03;
  double base_distance = 0.5;
  /// 0: the ten spots of a square around the target, at base_distance straight ahead,
  /// behind and beside it and 1.41 x base_distance at its corners (the paper's; pr2_lite
  /// reaches from its 0.71 m corners). n >= 3: n spots on the circle of radius
  /// base_distance, every 360/n degrees from the -x side, all as far as a robot that must
  /// stand about base_distance away reaches from (the real PR2 reaches nothing from the
  /// square's 1.13 m corners at 0.8 m).
  int base_headings = 0;
};

class HandCodedSampler final : public ParameterSampler {
 public:
  explicit HandCodedSampler(HandCodedSettings settings) : settings_(std::move(settings)) {}
  ParameterValue sample(const SampleContext& context, Rng& rng) override;
  bool canEnumerate() const override { return true; }
  std::vector<ParameterValue> enumerate(const SampleContext& context) const override;

 private:
  HandCodedSettings settings_;
};

}  // namespace refinery::baseline
