// obstruction_approach: whether the sample approaches its target from the side where the
// obstructions (movable and, unless `fixed: false`, fixed bodies) are. A negative weight teaches
// the sampler to come from the other side.
#include <algorithm>
#include <cmath>

#include "features/feature.h"

namespace refinery::learned {

namespace {

/// Σ_j w_j cos(target->sample, target->obstruction_j), clipped to [-1, 1], with
/// w_j = exp(-clearance_j / scale) fading obstructions far from the target. Horizontal
/// directions only. +1: the sample lies between the target and an obstruction next to it
/// (the approach comes from the obstruction's side); -1: it lies on the opposite side.
class ObstructionApproach final : public Feature {
 public:
  ObstructionApproach(double scale, bool fixed) : scale_(scale), fixed_(fixed) {}
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    const Eigen::Vector2d to_sample = (point.world - context.target).head<2>();
    double sum = 0.0;
    for (const Obstruction& o : context.obstructions) {
      if (o.fixed && !fixed_) continue;
      const Eigen::Vector2d to_obstruction = (o.position - context.target).head<2>();
      const double clearance = std::max(0.0, to_obstruction.norm() - o.radius);
      sum += std::exp(-clearance / scale_) * horizontalCosine(to_sample, to_obstruction);
    }
    out[0] = std::clamp(sum, -1.0, 1.0);
  }

 private:
  double scale_;
  bool fixed_;
};

}  // namespace

std::unique_ptr<Feature> makeObstructionApproach(ConfigReader& settings) {
  const double scale = settings.getPositive("scale", 0.2);
  return std::make_unique<ObstructionApproach>(scale, settings.get<bool>("fixed", true));
}

}  // namespace refinery::learned
