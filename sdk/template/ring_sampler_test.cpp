// The SDK's sampler conformance suite on the built plugin, loaded the way a run loads it;
// and the plugin's own settings checks.
#include <memory>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <refinery/error.h>
#include <refinery/plugin_loader.h>
#include <refinery/sdk/conformance/sampler.h>

namespace {

// RING_PLUGIN_DIR is the folder of librefinery_ring.so (set in CMakeLists.txt). Only that
// folder is searched, so the test cannot pick up an installed copy by mistake.
refinery::PluginPtr<refinery::ParameterSampler> makeRing(const std::string& yaml) {
  refinery::PluginLoader::Options options;
  options.paths = {RING_PLUGIN_DIR};
  options.use_environment = false;
  options.use_default_paths = false;
  refinery::PluginLoader loader(options);
  refinery::PluginContext context;
  context.config_file = "ring_sampler_test.yaml";
  context.key_path = "plugins.samplers.grasp_pose";
  return loader.create<refinery::ParameterSampler>("ring", YAML::Load(yaml), context);
}

}  // namespace

using refinery::testing::SamplerConformance;
using refinery::testing::SamplerFactoryParam;

INSTANTIATE_TEST_SUITE_P(
    Ring, SamplerConformance,
    ::testing::Values(
        SamplerFactoryParam{
            "ring",
            [] { return std::shared_ptr<refinery::ParameterSampler>(makeRing("{plugin: ring}")); }},
        // A ring wider than the 30 cm cube: samples are clamped into the bounds.
        SamplerFactoryParam{"wide_ring",
                            [] {
                              return std::shared_ptr<refinery::ParameterSampler>(
                                  makeRing("{plugin: ring, radius: 0.4, height: 0.2}"));
                            }}),
    SamplerFactoryParam::name);

TEST(RingSampler, SamplesLieOnTheRing) {
  auto sampler = makeRing("{plugin: ring, radius: 0.1, height: 0.02}");
  refinery::Rng rng(1);
  const refinery::SampleContext context =
      refinery::testing::cubeContext("grasp_pose", "can1", 3, 0.15);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd x = sampler->sample(context, rng).values;
    EXPECT_NEAR(x.head<2>().norm(), 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(x[2], 0.02);
  }
}

TEST(RingSampler, RefusesUnknownAndInvalidSettings) {
  EXPECT_THROW(makeRing("{plugin: ring, radus: 0.1}"), refinery::ConfigError);
  EXPECT_THROW(makeRing("{plugin: ring, radius: -1}"), refinery::ConfigError);
  EXPECT_THROW(makeRing("{plugin: ring, height: high}"), refinery::ConfigError);
}
