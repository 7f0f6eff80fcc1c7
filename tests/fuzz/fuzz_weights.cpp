// libFuzzer target: the weights files `refinery train` writes (WeightsFile::read: format,
// version, keys, finite numbers, history) and the learned sampler's load() of each
// sampler's entry (feature names, theta lengths), as `refinery run --weights` does them.
#include <cstddef>
#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "fuzz_common.h"
#include "learned_sampler.h"
#include "refinery/config.h"
#include "refinery/learning/weights_file.h"

namespace {

// The sampler every entry is loaded into: rbf makes theta's length depend on the dimension.
std::unique_ptr<refinery::learned::LearnedSampler> makeSampler() {
  refinery::ConfigReader reader(YAML::Load("{features: [target_distance, height, rbf]}"),
                                "fuzz.yaml", "sampler");
  refinery::learned::LearnedSettings settings = refinery::learned::readLearnedSettings(reader);
  reader.finish();
  return std::make_unique<refinery::learned::LearnedSampler>(std::move(settings));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = refinery::fuzz::writeInput(
      "weights.yaml", std::string(reinterpret_cast<const char*>(data), size));
  refinery::fuzz::expectOnlyRefineryErrors([&] {
    const refinery::WeightsFile weights = refinery::WeightsFile::read(file);
    for (const auto& entry : weights.samplers) {
      // (C++17: a structured binding cannot be captured by the lambda below.)
      const std::string& key = entry.first;
      const YAML::Node& node = entry.second;
      refinery::fuzz::expectOnlyRefineryErrors([&] {
        auto sampler = makeSampler();
        sampler->load(node, file.string() + " (" + key + ")");
        // The first use checks theta's length against the parameter's dimension.
        refinery::SampleContext context;
        context.type = "grasp_pose_left";
        context.bounds.lower = Eigen::Vector3d::Constant(-0.15);
        context.bounds.upper = Eigen::Vector3d::Constant(0.15);
        (void)sampler->logDensity(context, Eigen::Vector3d::Zero());
      });
    }
  });
  return 0;
}
