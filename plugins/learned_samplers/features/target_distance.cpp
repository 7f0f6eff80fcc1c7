// target_distance: how far the sample is from what it grasps or approaches (the paper's
// first feature), as a fraction of the farthest point of the bounds.
#include "features/feature.h"

namespace refinery::learned {

namespace {

/// |x| / max over the bounds' corners of |corner|, in [0, 1]. The bounds' frame origin is
/// the target, so |x| is the distance to it (for 2-D base poses, the horizontal distance).
class TargetDistance final : public Feature {
 public:
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    const Bounds& b = context.sample->bounds;
    const Eigen::VectorXd far = b.lower.cwiseAbs().cwiseMax(b.upper.cwiseAbs());
    const double reach = far.norm();
    out[0] = reach > 0.0 ? point.x->norm() / reach : 0.0;
  }
};

}  // namespace

std::unique_ptr<Feature> makeTargetDistance(ConfigReader& /*settings*/) {
  return std::make_unique<TargetDistance>();
}

}  // namespace refinery::learned
