// The `ring` sampler: proposes a value on a ring around the parameter's target. In the
// pick-place scenarios a grasp or putdown pose is an offset from the object (or the spot it
// goes to) in a 30 cm cube; the ring puts the gripper `radius` away from it, from a
// uniformly random direction in the horizontal plane, `height` above its centre.
#include <cmath>
#include <memory>
#include <string>

#include <refinery/config.h>
#include <refinery/error.h>
#include <refinery/parameter_sampler.h>
#include <refinery/sdk/register.h>

namespace ring_sampler {

struct RingSettings {
  double radius = 0.10;  ///< metres from the target, horizontally
  double height = 0.0;   ///< metres above the target's centre (third value, when there is one)
};

class RingSampler final : public refinery::ParameterSampler {
 public:
  explicit RingSampler(RingSettings settings) : settings_(settings) {}

  refinery::ParameterValue sample(const refinery::SampleContext& context,
                                  refinery::Rng& rng) override {
    const refinery::Bounds& bounds = context.bounds;
    if (bounds.dimension() < 2) {
      throw refinery::PluginError("ring sampler: parameter '" + context.parameter + "' has " +
                                  std::to_string(bounds.dimension()) +
                                  " dimensions; the ring needs at least 2");
    }
    // All randomness comes from `rng`, which the refiner seeds: the run's seed fixes it.
    const double angle = rng.uniform(-M_PI, M_PI);
    Eigen::VectorXd values(bounds.dimension());
    values[0] = settings_.radius * std::cos(angle);
    values[1] = settings_.radius * std::sin(angle);
    if (values.size() > 2) values[2] = settings_.height;
    for (Eigen::Index i = 3; i < values.size(); ++i)
      values[i] = rng.uniform(bounds.lower[i], bounds.upper[i]);
    // A sample must lie inside the bounds (the conformance suite checks it).
    return refinery::ParameterValue{values.cwiseMax(bounds.lower).cwiseMin(bounds.upper)};
  }

 private:
  RingSettings settings_;
};

/// Settings: radius (0.10 m), height (0 m). Any other key is an error naming its line.
class RingSamplerFactory final : public refinery::SamplerFactory {
 public:
  std::string description() const override {
    return "a ring of `radius` around the target, `height` above it (sdk/template)";
  }
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string& /*name*/, const YAML::Node& config,
      const refinery::PluginContext& context) const override {
    refinery::ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    RingSettings settings;
    settings.radius = reader.getPositive("radius", settings.radius, /*allow_zero=*/true);
    settings.height = reader.get<double>("height", settings.height);
    reader.finish();
    return std::make_unique<RingSampler>(settings);
  }
};

}  // namespace ring_sampler

// Registers the factory as `ring`: a config names it as {plugin: ring}. The factory's name
// must be unqualified here, hence the using-declaration.
using ring_sampler::RingSamplerFactory;
REFINERY_REGISTER_SAMPLER(RingSamplerFactory, "ring")
