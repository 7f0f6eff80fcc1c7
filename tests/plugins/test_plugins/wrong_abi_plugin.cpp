// A well-formed plugin built for another ABI version (see CMakeLists: ABI_VERSION 999).
#include "refinery/sdk/register.h"

class WrongAbiFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    return nullptr;
  }
};

REFINERY_REGISTER_SAMPLER(WrongAbiFactory, "test_wrong_abi")
