// A plugin whose dependency is missing at load time: the loader must report the dlerror text.
#include "refinery/sdk/register.h"

int refineryTestDependencyValue();

class UsesDependencyFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    return refineryTestDependencyValue() > 0 ? nullptr : nullptr;
  }
};

REFINERY_REGISTER_SAMPLER(UsesDependencyFactory, "test_uses_dependency")
