// Registers the `learned` sampler.
#include <algorithm>

#include "learned_sampler.h"
#include "refinery/config.h"
#include "refinery/sdk/register.h"

namespace refinery::learned {

/// Settings (all optional): features (default: target_distance, obstruction_distance,
/// obstruction_approach, height), metropolis {burn_in 100, proposal_scale 0.2, thin 4},
/// expectation_samples 32. docs/learned-samplers.md describes them.
/// A feature that reads the plan by roles the run's domain does not give its steps would
/// silently add zeros; refused at config time instead.
void requirePlanRoles(const FeatureSet& features, const std::vector<std::string>& provided,
                      const ConfigReader& reader) {
  for (const auto& name : features.names()) {
    for (const auto& entry : featureTable()) {
      if (name != entry.name) continue;
      for (const char* role : entry.plan_roles) {
        if (std::find(provided.begin(), provided.end(), role) != provided.end()) continue;
        std::string given;
        for (const auto& p : provided) given += (given.empty() ? "" : ", ") + p;
        reader.failAt("features", "feature '" + name + "' needs plan steps with the role '" + role +
                                      "', which the run's domain does not provide (its "
                                      "roles: " +
                                      (given.empty() ? "none" : given) + ")");
      }
    }
  }
}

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
    if (context.plan_roles) requirePlanRoles(settings.features, *context.plan_roles, reader);
    return std::make_unique<LearnedSampler>(std::move(settings));
  }
};

}  // namespace refinery::learned

using refinery::learned::LearnedSamplerFactory;
REFINERY_REGISTER_SAMPLER(LearnedSamplerFactory, "learned")
