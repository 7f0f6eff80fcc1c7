// Factories that fail in the ways a plugin can: a foreign exception, a core error, and
// a null object. The loader must turn each into a core error that names the plugin.
#include <stdexcept>

#include "refinery/config.h"
#include "refinery/sdk/register.h"

class ThrowingFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    throw std::runtime_error("boom from inside the plugin");
  }
};

class ConfigErrorFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    throw refinery::ConfigError("settings.yaml:3:7: bad setting");
  }
};

class NullFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    return nullptr;
  }
};

REFINERY_REGISTER_SAMPLER(ThrowingFactory, "test_throws")
REFINERY_REGISTER_SAMPLER(ConfigErrorFactory, "test_config_error")
REFINERY_REGISTER_SAMPLER(NullFactory, "test_null")
