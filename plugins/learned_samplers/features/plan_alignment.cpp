// Plan features (Chitnis et al. 2016, Sec. VII, future work): the sample against the current values of the
// plan's other parameters. Each interacts with x — a feature that did not would cancel out
// of q, which normalises over x.
#include "features/feature.h"
#include "refinery/plan_steps.h"

namespace refinery::learned {

namespace {

/// Horizontal approach direction of a 3-D grasp or putdown value: the value is the
/// pre-pose's offset from the target, so the gripper moves along minus it.
Eigen::Vector2d approach(const FeatureContext& context, const FeaturePoint& point) {
  return (context.target - point.world).head<2>();
}

/// cos(approach of this sample, approach of the plan's partner pose) in [-1, 1]; 0 when the
/// plan has no partner for this parameter, it is unassigned, or the parameter's type is
/// not the one the feature is for (`prefix`: grasp_pose or putdown_pose).
class PartnerAlignment final : public Feature {
 public:
  explicit PartnerAlignment(std::string_view role) : role_(role) {}
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    out[0] = 0.0;
    if (context.sample->role != role_ || !context.partner_approach) return;
    out[0] = horizontalCosine(approach(context, point), *context.partner_approach);
  }

 private:
  std::string_view role_;
};

/// cos(approach of this sample, direction from the plan's base pose to the target) in
/// [-1, 1]: +1 when the gripper comes from the robot's side. 0 without a base pose.
class BaseAlignment final : public Feature {
 public:
  void evaluate(const FeatureContext& context, const FeaturePoint& point,
                double* out) const override {
    out[0] = 0.0;
    if (!context.base_position || context.dimension < 2) return;
    out[0] = horizontalCosine(approach(context, point),
                              (context.target - *context.base_position).head<2>());
  }
};

}  // namespace

/// For grasps: agreement with the current putdown of the same object by the same arm.
std::unique_ptr<Feature> makePutdownAlignment(ConfigReader& /*settings*/) {
  return std::make_unique<PartnerAlignment>(roles::kGrasp);
}

/// For putdowns: agreement with the grasp that holds the object.
std::unique_ptr<Feature> makeGraspAlignment(ConfigReader& /*settings*/) {
  return std::make_unique<PartnerAlignment>(roles::kPlace);
}

std::unique_ptr<Feature> makeBaseAlignment(ConfigReader& /*settings*/) {
  return std::make_unique<BaseAlignment>();
}

}  // namespace refinery::learned
