// Cost of one sample() of the `learned` sampler (loaded as a run loads it) for a grasp of
// can1 on the paper's table (examples/scenes/paper_table.yaml, two obstructions), with the
// default features (target_distance, obstruction_distance, obstruction_approach, height)
// and a trained-looking θ, as a function of the Metropolis burn-in. One sample() runs two
// chains of burn_in steps plus expectation_samples x thin steps (32 x 4 here) for E_q[f];
// "theta0" is the untrained case (uniform, no chain, 32 uniform draws for E_q[f]).
// Arguments: burn_in; for BM_LearnedSampleRbf also k (rbf on a k^3 grid: k^3 more features).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "plugin_support.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"
#include "refinery/scene.h"

namespace {

using namespace refinery;

struct Fixture {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<SceneState> state;
  SampleContext context;
  PluginPtr<ParameterSampler> sampler;

  Fixture(const std::string& settings, const YAML::Node& weights) {
    scene = Scene::load(std::filesystem::path(REFINERY_SOURCE_DIR) /
                        "examples/scenes/paper_table.yaml");
    state = std::make_unique<SceneState>(scene);
    context.parameter = "gp_can1_left";
    context.type = "grasp_pose_left";
    context.target = "can1";
    context.bounds.lower = Eigen::Vector3d::Constant(-0.15);
    context.bounds.upper = Eigen::Vector3d::Constant(0.15);
    context.frame = Pose::Identity();
    context.frame.translation() = state->pose("can1").translation();
    context.scene = scene.get();
    context.state = state.get();
    PluginLoader loader(test::buildTreePlugins());
    sampler = loader.create<ParameterSampler>("learned", YAML::Load(settings), {});
    if (weights.IsMap()) dynamic_cast<LearnableSampler&>(*sampler).load(weights, "bench");
  }
};

void run(benchmark::State& st, Fixture& fixture) {
  Rng rng(1);
  for (auto _ : st) benchmark::DoNotOptimize(fixture.sampler->sample(fixture.context, rng));
  st.SetItemsProcessed(st.iterations());
}

void BM_LearnedSample(benchmark::State& st) {
  const std::string settings =
      "{plugin: learned, metropolis: {burn_in: " + std::to_string(st.range(0)) +
      "}, expectation_samples: 32}";
  Fixture fixture(settings, YAML::Load("{features: [target_distance, obstruction_distance, "
                                       "obstruction_approach, height], "
                                       "theta: {grasp_pose_left: [-1.0, -2.0, -3.0, 0.5]}}"));
  run(st, fixture);
}
BENCHMARK(BM_LearnedSample)->Arg(0)->Arg(25)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);

void BM_LearnedSampleTheta0(benchmark::State& st) {
  Fixture fixture("{plugin: learned, expectation_samples: 32}", YAML::Node());
  run(st, fixture);
}
BENCHMARK(BM_LearnedSampleTheta0)->Unit(benchmark::kMicrosecond);

void BM_LearnedSampleRbf(benchmark::State& st) {
  const int k = static_cast<int>(st.range(1));
  const std::string settings =
      "{plugin: learned, features: [target_distance, {rbf: {k: " + std::to_string(k) +
      "}}], metropolis: {burn_in: " + std::to_string(st.range(0)) + "}, expectation_samples: 32}";
  YAML::Node weights = YAML::Load("{features: [target_distance, rbf], theta: {}}");
  YAML::Node theta(YAML::NodeType::Sequence);
  for (int i = 0; i < 1 + k * k * k; ++i) theta.push_back(0.1 * ((i % 7) - 3));
  weights["theta"]["grasp_pose_left"] = theta;
  Fixture fixture(settings, weights);
  run(st, fixture);
}
BENCHMARK(BM_LearnedSampleRbf)->Args({100, 3})->Args({100, 5})->Unit(benchmark::kMicrosecond);

}  // namespace
