// The SDK's sampler conformance suite on the in-tree samplers (`uniform`, `baseline`, and
// `learned` when it is built, loaded from the build's plugin folder) and on a toy
// LearnableSampler, so that the learnable checks run even without a learned plugin.
#include "plugin_factories.h"
#include "refinery/parameter_sampler.h"
#include "refinery/sdk/conformance/sampler.h"
#include "toy_learnable_sampler.h"

namespace {

using refinery::ParameterSampler;
using refinery::testing::SamplerFactoryParam;

SamplerFactoryParam plugin(const std::string& name, const std::string& yaml = "{}",
                           const std::string& label = "") {
  return {label.empty() ? name : label, [name, yaml] {
            return refinery::test::makeBuiltPlugin<ParameterSampler>(
                name, "plugins.samplers.grasp_pose", yaml);
          }};
}

}  // namespace

using refinery::testing::LearnableSamplerConformance;
using refinery::testing::SamplerConformance;

const SamplerFactoryParam kToyLearnable{
    "toy_learnable", [] {
      return std::shared_ptr<ParameterSampler>(
          std::make_shared<refinery::test::ToyLearnableSampler>());
    }};

INSTANTIATE_TEST_SUITE_P(Plugins, SamplerConformance,
                         ::testing::Values(plugin("uniform"), plugin("baseline"),
                                           plugin("baseline",
                                                  "{grasp_approaches: 5, grasp_heights: [0.2]}",
                                                  "baseline_clamped"),
                                           kToyLearnable),
                         SamplerFactoryParam::name);

INSTANTIATE_TEST_SUITE_P(Toy, LearnableSamplerConformance, ::testing::Values(kToyLearnable),
                         SamplerFactoryParam::name);

#ifdef REFINERY_TEST_LEARNED_SAMPLER  // set by CMake when plugins/learned_samplers is built
INSTANTIATE_TEST_SUITE_P(Learned, SamplerConformance, ::testing::Values(plugin("learned")),
                         SamplerFactoryParam::name);
INSTANTIATE_TEST_SUITE_P(Learned, LearnableSamplerConformance, ::testing::Values(plugin("learned")),
                         SamplerFactoryParam::name);
#endif
