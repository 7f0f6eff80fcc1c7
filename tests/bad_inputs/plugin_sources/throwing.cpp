// Hostile factories for the bad-input corpus: a factory that throws a standard exception,
// one whose message spans several lines, one that throws something that is no exception
// at all, and one that returns nothing. The loader must turn each into one located error.
#include <stdexcept>

#include "refinery/sdk/register.h"

namespace {

class ThrowsFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    throw std::runtime_error("the factory refuses to work");
  }
};

class MultiLineFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    throw std::runtime_error("first line of the complaint\nsecond line\n\nfourth line");
  }
};

class ThrowsIntFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    throw 42;
  }
};

class NullFactory final : public refinery::SamplerFactory {
 public:
  std::unique_ptr<refinery::ParameterSampler> create(
      const std::string&, const YAML::Node&, const refinery::PluginContext&) const override {
    return nullptr;
  }
};

}  // namespace

REFINERY_REGISTER_SAMPLER(ThrowsFactory, "bad_throws")
REFINERY_REGISTER_SAMPLER(MultiLineFactory, "bad_multi_line")
REFINERY_REGISTER_SAMPLER(ThrowsIntFactory, "bad_throws_int")
REFINERY_REGISTER_SAMPLER(NullFactory, "bad_null")
