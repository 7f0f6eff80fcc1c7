// The weights file: a round trip keeps everything, and every way a file can be wrong is an
// error that names the file and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fake_learnable.h"
#include "plugin_support.h"
#include "refinery/learning/weights_file.h"
#include "refinery/plugin_loader.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

YAML::Node samplerNode(std::vector<std::string> features, std::vector<double> theta) {
  YAML::Node node;
  for (const auto& f : features) node["features"].push_back(f);
  for (double x : theta) node["theta"]["grasp_pose_left"].push_back(x);
  return node;
}

WeightsFile example() {
  WeightsFile w;
  w.config = "examples/pick_place/scenario1_learned.yaml";
  w.seed = 17;
  w.training.problems = 3;
  w.training.samples_per_problem = 9;
  w.training.episode_length = 2;
  w.training.step_size = 0.125;
  w.training.rewards.motion_success = 6.5;
  w.samplers["grasp_pose"] = samplerNode({"target_distance", "height"}, {0.1, -2.0 / 3.0});
  w.history.push_back(
      {0, 0.0, {{"grasp_pose", samplerNode({"target_distance", "height"}, {0, 0})}}});
  w.history.push_back(
      {3, 12.25, {{"grasp_pose", samplerNode({"target_distance", "height"}, {0.1, -2.0 / 3.0})}}});
  return w;
}

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path file = test::scratchDir("weights", name) / "w.yaml";
  std::ofstream(file) << text;
  return file;
}

std::string errorOf(const fs::path& file) {
  try {
    WeightsFile::read(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

TEST(WeightsFile, RoundTripKeepsEverything) {
  const WeightsFile w = example();
  const fs::path file = test::scratchDir("weights", "roundtrip") / "w.yaml";
  w.write(file);
  const WeightsFile r = WeightsFile::read(file);
  EXPECT_EQ(r.config, w.config);
  EXPECT_EQ(r.seed, 17u);
  EXPECT_EQ(r.training.problems, 3);
  EXPECT_EQ(r.training.samples_per_problem, 9);
  EXPECT_EQ(r.training.episode_length, 2);
  EXPECT_EQ(r.training.step_size, 0.125);
  EXPECT_EQ(r.training.rewards.motion_success, 6.5);
  EXPECT_EQ(r.training.rewards.ik_infeasible, -1.0);
  ASSERT_EQ(r.samplers.count("grasp_pose"), 1u);
  const YAML::Node theta = r.samplers.at("grasp_pose")["theta"]["grasp_pose_left"];
  EXPECT_EQ(theta[1].as<double>(), -2.0 / 3.0);  // exactly: 17 digits
  EXPECT_EQ(r.samplers.at("grasp_pose")["features"][1].as<std::string>(), "height");
  ASSERT_EQ(r.history.size(), 2u);
  EXPECT_EQ(r.history[1].problems_done, 3);
  EXPECT_EQ(r.history[1].mean_reward, 12.25);
  EXPECT_EQ(r.history[1].samplers.at("grasp_pose")["theta"]["grasp_pose_left"][0].as<double>(),
            0.1);
  EXPECT_EQ(r.toYaml(), w.toYaml());
}

TEST(WeightsFile, WrongVersionNamesTheFileAndBothVersions) {
  std::string text = example().toYaml();
  replace(text, "version: 1", "version: 2");
  const fs::path file = writeText("version", text);
  const std::string message = errorOf(file);
  EXPECT_NE(message.find(file.string() + ":2:"), std::string::npos) << message;
  EXPECT_NE(message.find("version 2"), std::string::npos) << message;
  EXPECT_NE(message.find("version 1"), std::string::npos) << message;
}

TEST(WeightsFile, NotAWeightsFileIsRefused) {
  std::string text = example().toYaml();
  replace(text, "format: refinery-weights", "format: something-else");
  EXPECT_NE(errorOf(writeText("format", text)).find("not a weights file"), std::string::npos);
}

TEST(WeightsFile, TruncatedFileIsAnErrorAtItsLine) {
  const std::string text = example().toYaml();
  // Cut inside the flow mapping of the training settings: unterminated, so malformed YAML.
  const std::string cut = text.substr(0, text.find("samples_per_problem"));
  const fs::path file = writeText("truncated", cut);
  const std::string message = errorOf(file);
  EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
  // Cut before the samplers: well-formed, but the samplers are missing.
  const std::string early = text.substr(0, text.find("samplers:"));
  const std::string missing = errorOf(writeText("truncated-early", early));
  EXPECT_NE(missing.find("missing required key 'samplers'"), std::string::npos) << missing;
}

TEST(WeightsFile, NanWeightIsAnErrorAtItsLine) {
  std::string text = example().toYaml();
  replace(text, "0.10000000000000001", ".nan");
  const fs::path file = writeText("nan", text);
  const std::string message = errorOf(file);
  EXPECT_NE(message.find(file.string() + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("samplers.grasp_pose.theta.grasp_pose_left"), std::string::npos)
      << message;
  EXPECT_NE(message.find("finite"), std::string::npos) << message;
}

TEST(WeightsFile, MissingKeysAreNamed) {
  for (const std::string key : {"seed", "training"}) {
    YAML::Node root = YAML::Load(example().toYaml());
    root.remove(key);
    YAML::Emitter out;
    out << root;
    const std::string message = errorOf(writeText("missing-" + key, out.c_str()));
    EXPECT_NE(message.find("missing required key '" + key + "'"), std::string::npos) << message;
  }
  YAML::Node root = YAML::Load(example().toYaml());
  root["samplers"]["grasp_pose"].remove("theta");
  YAML::Emitter out;
  out << root;
  const std::string message = errorOf(writeText("missing-theta", out.c_str()));
  EXPECT_NE(message.find("samplers.grasp_pose: missing required key 'theta'"), std::string::npos)
      << message;
}

TEST(WeightsFile, UnknownKeyIsRefused) {
  const std::string message = errorOf(writeText("unknown", example().toYaml() + "extra: 1\n"));
  EXPECT_NE(message.find("extra"), std::string::npos) << message;
}

TEST(WeightsFile, LoadWeightsHandsEachSamplerItsNodeAndChecksTheKeys) {
  test::FakeLearnable learnable;
  test::FakePlain plain;
  WeightsFile w;
  w.samplers["grasp_pose"] = samplerNode({"fake"}, {1.5});
  loadWeights(w, "w.yaml", {{"grasp_pose", &learnable}, {"base_pose", &plain}});
  EXPECT_EQ(learnable.loaded["theta"]["grasp_pose_left"][0].as<double>(), 1.5);

  auto messageOf = [](const WeightsFile& file, const std::map<std::string, ParameterSampler*>& s) {
    try {
      loadWeights(file, "w.yaml", s);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(messageOf(w, {{"putdown_pose", &learnable}})
                .find("samplers.grasp_pose: the config has no sampler"),
            std::string::npos);
  EXPECT_NE(messageOf(w, {{"grasp_pose", &plain}}).find("not learnable"), std::string::npos);
  EXPECT_NE(messageOf(WeightsFile{}, {{"grasp_pose", &learnable}})
                .find("missing required key 'grasp_pose'"),
            std::string::npos);
}

TEST(WeightsFile, WrongFeaturesOfTheLearnedPluginSayWhatDiffers) {
  PluginLoader loader(test::buildTreePlugins());
  const YAML::Node settings = YAML::Load("{plugin: learned, features: [target_distance, height]}");
  PluginContext ctx;
  ctx.config_file = "run.yaml";
  ctx.key_path = "plugins.samplers.grasp_pose";
  auto sampler = loader.create<ParameterSampler>("learned", settings, ctx);
  WeightsFile w;
  w.samplers["grasp_pose"] = samplerNode({"target_distance", "obstruction_distance"}, {0.5, 0.5});
  try {
    loadWeights(w, "w.yaml", {{"grasp_pose", sampler.get()}});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("w.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("obstruction_distance"), std::string::npos) << message;
    EXPECT_NE(message.find("height"), std::string::npos) << message;
  }
  // The matching features load, and the sampler then saves the same theta.
  w.samplers["grasp_pose"] = samplerNode({"target_distance", "height"}, {0.5, -0.25});
  loadWeights(w, "w.yaml", {{"grasp_pose", sampler.get()}});
  const YAML::Node saved = dynamic_cast<LearnableSampler&>(*sampler).save();
  EXPECT_EQ(saved["theta"]["grasp_pose_left"][1].as<double>(), -0.25);
}

}  // namespace
}  // namespace refinery
