// A well-formed sampler plugin built for another plugin ABI (CMakeLists: ABI_VERSION 12345).
#include "refinery/sdk/register.h"

namespace {

class WrongAbiFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    return nullptr;
  }
};

}  // namespace

REFINERY_REGISTER_SAMPLER(WrongAbiFactory, "bad_wrong_abi")
