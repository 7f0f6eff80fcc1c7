// height: how high above the target (the object's centre, the resting point of a putdown)
// the sample lies.
#include <algorithm>
#include <cmath>

#include "features/feature.h"

namespace refinery::learned {

namespace {

/// (world z - target z) / max(|lower_z|, |upper_z|) in [-1, 1] for 3-D values; 0 for
/// values without a height (2-D base poses).
class Height final : public Feature {
 public:
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    if (context.dimension < 3) {
      out[0] = 0.0;
      return;
    }
    const Bounds& b = context.sample->bounds;
    const double reach = std::max(std::abs(b.lower[2]), std::abs(b.upper[2]));
    out[0] =
        reach > 0.0 ? std::clamp((point.world.z() - context.target.z()) / reach, -1.0, 1.0) : 0.0;
  }
};

}  // namespace

std::unique_ptr<Feature> makeHeight(ConfigReader& /*settings*/) {
  return std::make_unique<Height>();
}

}  // namespace refinery::learned
