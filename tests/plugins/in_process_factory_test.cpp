// PluginLoader::addFactory: factories that live in the process (the Python module's
// samplers) are found by name like a library's plugins, before them.
#include <memory>

#include <gtest/gtest.h>

#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"

namespace refinery {
namespace {

class FixedSampler final : public ParameterSampler {
 public:
  explicit FixedSampler(double value) : value_(value) {}
  ParameterValue sample(const SampleContext& context, Rng&) override {
    return ParameterValue{Eigen::VectorXd::Constant(context.bounds.dimension(), value_)};
  }

 private:
  double value_;
};

class FixedFactory final : public SamplerFactory {
 public:
  explicit FixedFactory(double value) : value_(value) {}
  std::unique_ptr<ParameterSampler> create(const std::string&, const YAML::Node&,
                                           const PluginContext&) const override {
    return std::make_unique<FixedSampler>(value_);
  }
  std::string description() const override { return "a fixed value"; }

 private:
  double value_;
};

PluginLoader goodFolderLoader() {
  PluginLoader::Options options;
  options.paths = {std::filesystem::path(TEST_PLUGIN_ROOT) / "good"};
  options.use_environment = false;
  options.use_default_paths = false;
  return PluginLoader(options);
}

double sampleOnce(ParameterSampler& sampler) {
  SampleContext context;
  context.bounds.lower = Eigen::VectorXd::Zero(1);
  context.bounds.upper = Eigen::VectorXd::Ones(1);
  Rng rng(1);
  return sampler.sample(context, rng).values[0];
}

TEST(InProcessFactory, IsFoundBeforeALibrarysPluginOfTheSameName) {
  PluginLoader loader = goodFolderLoader();
  ASSERT_TRUE(loader.has(PluginInterface::Sampler, "test_constant"));  // from the library
  loader.addFactory(PluginInterface::Sampler, "test_constant", std::make_shared<FixedFactory>(0.25),
                    "python:test.Fixed");
  auto sampler = loader.create<ParameterSampler>("test_constant", YAML::Node(), {});
  EXPECT_DOUBLE_EQ(sampleOnce(*sampler), 0.25);
  int listed = 0;
  for (const auto& info : loader.list()) {
    if (info.name != "test_constant") continue;
    ++listed;
    EXPECT_EQ(info.library.string(), "python:test.Fixed");
    EXPECT_EQ(info.description, "a fixed value");
  }
  EXPECT_EQ(listed, 1) << "the library's plugin of that name is shadowed, not listed twice";
}

TEST(InProcessFactory, ObjectsHoldTheFactoryAndALaterOneReplacesIt) {
  std::weak_ptr<FixedFactory> first_alive;
  PluginPtr<ParameterSampler> sampler;
  {
    PluginLoader loader = goodFolderLoader();
    auto first = std::make_shared<FixedFactory>(0.5);
    first_alive = first;
    loader.addFactory(PluginInterface::Sampler, "fixed", std::move(first), "first");
    sampler = loader.create<ParameterSampler>("fixed", YAML::Node(), {});
    loader.addFactory(PluginInterface::Sampler, "fixed", std::make_shared<FixedFactory>(0.75),
                      "second");
    EXPECT_DOUBLE_EQ(sampleOnce(*loader.create<ParameterSampler>("fixed", YAML::Node(), {})), 0.75);
  }
  EXPECT_FALSE(first_alive.expired()) << "its object keeps the factory, as a library's would";
  EXPECT_DOUBLE_EQ(sampleOnce(*sampler), 0.5);
  sampler.reset();
  EXPECT_TRUE(first_alive.expired());
}

}  // namespace
}  // namespace refinery
