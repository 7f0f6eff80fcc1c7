// obstruction_distance: closeness of the sample to the nearest obstruction: another movable
// object (the paper's second feature) or, unless `fixed: false`, a fixed body such as a post.
#include <algorithm>
#include <cmath>

#include "features/feature.h"

namespace refinery::learned {

namespace {

/// exp(-d / scale), d the clearance from the sample's world position to the nearest
/// obstruction's surface (horizontal radius subtracted, at least 0): 1 touching, ~0 far
/// away, 0 without obstructions. 3-D samples use the 3-D distance to the obstruction's
/// frame; 2-D base poses the horizontal one.
class ObstructionDistance final : public Feature {
 public:
  ObstructionDistance(double scale, bool fixed) : scale_(scale), fixed_(fixed) {}
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    double nearest = INFINITY;
    for (const Obstruction& o : context.obstructions) {
      if (o.fixed && !fixed_) continue;
      const Eigen::Vector3d d = point.world - o.position;
      const double centre = context.dimension >= 3 ? d.norm() : d.head<2>().norm();
      nearest = std::min(nearest, std::max(0.0, centre - o.radius));
    }
    out[0] = std::isfinite(nearest) ? std::exp(-nearest / scale_) : 0.0;
  }

 private:
  double scale_;
  bool fixed_;
};

}  // namespace

std::unique_ptr<Feature> makeObstructionDistance(ConfigReader& settings) {
  const double scale = settings.getPositive("scale", 0.1);
  return std::make_unique<ObstructionDistance>(scale, settings.get<bool>("fixed", true));
}

}  // namespace refinery::learned
