#include "uniform_sampler.h"

#include <cmath>

#include "refinery/config.h"
#include "refinery/sdk/register.h"

namespace refinery::baseline {

ParameterValue UniformSampler::sample(const SampleContext& context, Rng& rng) {
  const Bounds& bounds = context.bounds;
  if (bounds.lower.size() != bounds.upper.size()) {
    throw PluginError("uniform sampler: parameter '" + context.parameter +
                      "' has bounds of different sizes (" + std::to_string(bounds.lower.size()) +
                      " and " + std::to_string(bounds.upper.size()) + ")");
  }
  ParameterValue value;
  value.values.resize(bounds.lower.size());
  for (Eigen::Index i = 0; i < bounds.lower.size(); ++i) {
    const double lo = bounds.lower[i];
    const double hi = bounds.upper[i];
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) {
      throw PluginError("uniform sampler: parameter '" + context.parameter + "' dimension " +
                        std::to_string(i) + " has invalid bounds [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
    }
    value.values[i] = rng.uniform(lo, hi);
  }
  return value;
}

/// Settings: none (the `plugin:` key only). The randomness comes from the Rng the
/// refiner passes in, so the run's seed fixes every sample.
class UniformSamplerFactory final : public SamplerFactory {
 public:
  std::string description() const override {
    return "uniform over the parameter's bounds (no settings)";
  }
  std::unique_ptr<ParameterSampler> create(const std::string& /*name*/, const YAML::Node& config,
                                           const PluginContext& context) const override {
    ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    reader.finish();
    return std::make_unique<UniformSampler>();
  }
};

}  // namespace refinery::baseline

using refinery::baseline::UniformSamplerFactory;
REFINERY_REGISTER_SAMPLER(UniformSamplerFactory, "uniform")
