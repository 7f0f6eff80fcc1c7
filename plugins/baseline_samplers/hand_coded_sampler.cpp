#include "hand_coded_sampler.h"

#include <cmath>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/plan_steps.h"
#include "refinery/sdk/register.h"

namespace refinery::baseline {

namespace {

ParameterValue clampedInto(const Bounds& bounds, Eigen::VectorXd values) {
  return ParameterValue{values.cwiseMax(bounds.lower).cwiseMin(bounds.upper)};
}

}  // namespace

std::vector<ParameterValue> HandCodedSampler::enumerate(const SampleContext& context) const {
  const Bounds& bounds = context.bounds;
  std::vector<ParameterValue> values;
  // Which distribution is the parameter's declared role (SampleContext::role), not its
  // type's name.
  if (context.role == roles::kGrasp) {
    if (bounds.dimension() != 3)
      throw PluginError("baseline sampler: a grasp parameter needs 3 dimensions");
    // The robot's side (-x) first, then alternating around the object.
    std::vector<double> angles{M_PI};
    const double step = 2.0 * M_PI / settings_.grasp_approaches;
    for (int k = 1; static_cast<int>(angles.size()) < settings_.grasp_approaches; ++k) {
      angles.push_back(M_PI + k * step);
      if (static_cast<int>(angles.size()) < settings_.grasp_approaches)
        angles.push_back(M_PI - k * step);
    }
    for (double height : settings_.grasp_heights) {
      for (double angle : angles) {
        values.push_back(clampedInto(
            bounds, Eigen::Vector3d(settings_.grasp_standoff * std::cos(angle),
                                    settings_.grasp_standoff * std::sin(angle), height)));
      }
    }
    if (settings_.top_grasps) {
      // Straight above; the millimetre of horizontal offset only says which way the hand
      // faces (the operator derives the orientation from the value's direction).
      for (double angle : {M_PI, M_PI / 2, 0.0, -M_PI / 2}) {
        values.push_back(
            clampedInto(bounds, Eigen::Vector3d(1e-3 * std::cos(angle), 1e-3 * std::sin(angle),
                                                settings_.top_grasp_height)));
      }
    }
  } else if (context.role == roles::kPlace) {
    if (bounds.dimension() != 3)
      throw PluginError("baseline sampler: a place parameter needs 3 dimensions");
    for (double angle : {M_PI, M_PI / 2, -M_PI / 2, 0.0}) {
      values.push_back(clampedInto(
          bounds,
          Eigen::Vector3d(settings_.putdown_standoff * std::cos(angle),
                          settings_.putdown_standoff * std::sin(angle), settings_.putdown_height)));
    }
  } else if (context.role == roles::kBase) {
    if (bounds.dimension() != 2)
      throw PluginError("baseline sampler: a base parameter needs 2 dimensions");
    const double d = settings_.base_distance;
    if (settings_.base_headings > 0) {
      for (int k = 0; k < settings_.base_headings; ++k) {
        const double angle = M_PI + 2.0 * M_PI * k / settings_.base_headings;
        values.push_back(
            clampedInto(bounds, Eigen::Vector2d(d * std::cos(angle), d * std::sin(angle))));
      }
      return values;
    }
    const Eigen::Vector2d spots[] = {{-d, 0.0}, {-d, 0.5 * d}, {-d, -0.5 * d}, {-d, d}, {-d, -d},
                                     {0.0, d},  {0.0, -d},     {d, 0.0},       {d, d},  {d, -d}};
    for (const auto& spot : spots) values.push_back(clampedInto(bounds, spot));
  } else {
    throw PluginError("baseline sampler: no hand-coded distribution for parameter type '" +
                      context.type + "' of role '" + context.role +
                      "' (it serves the roles grasp, place and base)");
  }
  return values;
}

ParameterValue HandCodedSampler::sample(const SampleContext& context, Rng& rng) {
  const auto values = enumerate(context);
  return values[rng.index(values.size())];
}

/// Settings (all optional): grasp_approaches (8), grasp_standoff (0.10 m), grasp_heights
/// ([0, 0.05] m above the object's centre), top_grasps (false), top_grasp_height (0.15 m
/// above the object's centre), putdown_standoff (0.10 m), putdown_height
/// (0.03 m), base_distance (0.5 m), base_headings (0: the square's ten spots).
class HandCodedSamplerFactory final : public SamplerFactory {
 public:
  std::string description() const override {
    return "hand-coded discrete grasps, cardinal putdowns and base spots (the paper's baseline); "
           "can enumerate";
  }
  std::unique_ptr<ParameterSampler> create(const std::string& /*name*/, const YAML::Node& config,
                                           const PluginContext& context) const override {
    ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    HandCodedSettings s;
    s.grasp_approaches =
        static_cast<int>(reader.getInt("grasp_approaches", s.grasp_approaches, 1, 360));
    s.grasp_standoff = reader.getPositive("grasp_standoff", s.grasp_standoff);
    s.grasp_heights = reader.get<std::vector<double>>("grasp_heights", s.grasp_heights);
    if (s.grasp_heights.empty()) reader.failAt("grasp_heights", "needs at least one height");
    s.top_grasps = reader.get<bool>("top_grasps", s.top_grasps);
    s.top_grasp_height = reader.getPositive("top_grasp_height", s.top_grasp_height);
    s.putdown_standoff = reader.getPositive("putdown_standoff", s.putdown_standoff);
    s.putdown_height = reader.get<double>("putdown_height", s.putdown_height);
    s.base_distance = reader.getPositive("base_distance", s.base_distance);
    s.base_headings = static_cast<int>(reader.getInt("base_headings", s.base_headings, 0, 360));
    if (s.base_headings == 1 || s.base_headings == 2)
      reader.failAt("base_headings", "needs 0 (the square's spots) or at least 3");
    reader.finish();
    return std::make_unique<HandCodedSampler>(s);
  }
};

}  // namespace refinery::baseline

using refinery::baseline::HandCodedSamplerFactory;
REFINERY_REGISTER_SAMPLER(HandCodedSamplerFactory, "baseline")
