// Registers the `learned` sampler.
#include "learned_sampler.h"
#include "refinery/config.h"
#include "refinery/sdk/register.h"

namespace refinery::learned {

/// Settings (all optional): features (default: target_distance, obstruction_distance,
/// obstruction_approach, height), metropolis {burn_in 100, proposal_scale 0.2, thin 4},
/// expectation_samples 32. docs/learned-samplers.md describes them.
class LearnedSamplerFactory final : public SamplerFactory {
 public:
  std::string description() const override {
    return "q(x) ∝ exp(θ·f(x)) per parameter type, sampled by Metropolis, trained by policy "
           "gradient (uniform until trained)";
  }
  std::unique_ptr<ParameterSampler> create(const std::string& /*name*/, const YAML::Node& config,
                                           const PluginContext& context) const override {
    ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    LearnedSettings settings = readLearnedSettings(reader);
    reader.finish();
    return std::make_unique<LearnedSampler>(std::move(settings));
  }
};

}  // namespace refinery::learned

using refinery::learned::LearnedSamplerFactory;
REFINERY_REGISTER_SAMPLER(LearnedSamplerFactory, "learned")
