// save() and load(): a round trip keeps every θ and the densities; a file whose features,
// lengths or numbers do not fit the configuration is refused with a message saying what.
#include <gtest/gtest.h>

#include "learning_support.h"
#include "refinery/error.h"

namespace refinery::learned {
namespace {

using testing::cubeContext;
using testing::makeLearned;
using testing::vec;

constexpr const char* kSettings = "{features: [target_distance, height, {rbf: {k: 2}}]}";

std::string loadError(LearnedSampler& sampler, const std::string& yaml) {
  try {
    sampler.load(YAML::Load(yaml), "weights.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LearnedWeights, SaveThenLoadRoundTripsEveryTypeAndTheDensities) {
  auto trained = makeLearned(kSettings);
  Eigen::VectorXd left(10);
  Eigen::VectorXd right(10);
  for (int i = 0; i < 10; ++i) {
    left[i] = 0.1 * i - 0.37;
    right[i] = 1.0 / (i + 3.0);
  }
  trained->setTheta("grasp_pose_left", left);
  trained->setTheta("grasp_pose_right", right);
  const std::string text = YAML::Dump(trained->save());

  const YAML::Node saved = YAML::Load(text);
  ASSERT_EQ(saved["features"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"target_distance", "height", "rbf"}));
  ASSERT_EQ(saved["theta"].size(), 2u);

  auto loaded = makeLearned(kSettings);
  loaded->load(saved, "weights.yaml");
  ASSERT_NE(loaded->theta("grasp_pose_left"), nullptr);
  ASSERT_NE(loaded->theta("grasp_pose_right"), nullptr);
  EXPECT_EQ(*loaded->theta("grasp_pose_left"), left);  // exact: YAML keeps 17 digits
  EXPECT_EQ(*loaded->theta("grasp_pose_right"), right);
  const SampleContext context = cubeContext("grasp_pose_right");
  const Eigen::Vector3d x(0.1, -0.05, 0.02);
  EXPECT_EQ(loaded->logDensity(context, x), trained->logDensity(context, x));
  EXPECT_NE(loaded->logDensity(context, x), 0.0);
}

TEST(LearnedWeights, TypesMissingFromTheFileStayUniform) {
  auto sampler = makeLearned(kSettings);
  sampler->setTheta("putdown_pose_left", Eigen::VectorXd::Ones(10));
  sampler->load(YAML::Load("{features: [target_distance, height, rbf], theta: {grasp_pose_left: "
                           "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}}"),
                "weights.yaml");
  EXPECT_EQ(sampler->theta("putdown_pose_left"), nullptr);
  EXPECT_EQ(sampler->logDensity(cubeContext("putdown_pose_left"), Eigen::Vector3d(0.1, 0, 0)), 0.0);
}

TEST(LearnedWeights, DifferentFeaturesAreNamedWithTheFile) {
  auto sampler = makeLearned(kSettings);
  const std::string message =
      loadError(*sampler, "{features: [target_distance, obstruction_distance, rbf], theta: {}}");
  EXPECT_NE(message.find("weights.yaml:1:"), std::string::npos) << message;
  EXPECT_NE(message.find("only in the file: [obstruction_distance]"), std::string::npos) << message;
  EXPECT_NE(message.find("only in the config: [height]"), std::string::npos) << message;
  const std::string order =
      loadError(*sampler, "{features: [height, target_distance, rbf], theta: {}}");
  EXPECT_NE(order.find("different order"), std::string::npos) << order;
}

TEST(LearnedWeights, NonFiniteAndNonNumericWeightsAreRefused) {
  auto sampler = makeLearned("{features: [target_distance, height]}");
  const std::string nan =
      loadError(*sampler, "{features: [target_distance, height], theta: {g: [1, .nan]}}");
  EXPECT_NE(nan.find("weights.yaml:1:"), std::string::npos) << nan;
  EXPECT_NE(nan.find("theta.g[1]: not a finite number"), std::string::npos) << nan;
  const std::string inf =
      loadError(*sampler, "{features: [target_distance, height], theta: {g: [-.inf, 1]}}");
  EXPECT_NE(inf.find("theta.g[0]: not a finite number"), std::string::npos) << inf;
  const std::string word =
      loadError(*sampler, "{features: [target_distance, height], theta: {g: [1, heavy]}}");
  EXPECT_NE(word.find("expected a number, got 'heavy'"), std::string::npos) << word;
}

TEST(LearnedWeights, WrongLengthsAreRefusedAtLoadOrFirstUse) {
  auto fixed = makeLearned("{features: [target_distance, height]}");
  const std::string message =
      loadError(*fixed, "{features: [target_distance, height], theta: {g: [1, 2, 3]}}");
  EXPECT_NE(message.find("theta.g: has 3 numbers"), std::string::npos) << message;
  EXPECT_NE(message.find("give 2"), std::string::npos) << message;

  // rbf's length depends on the dimension: 1 + 2^d numbers fit d = 1..3 at load time...
  auto rbf = makeLearned("{features: [target_distance, {rbf: {k: 2}}]}");
  EXPECT_NE(loadError(*rbf, "{features: [target_distance, rbf], theta: {g: [1, 2, 3, 4]}}")
                .find("give 3 or 5 or 9"),
            std::string::npos);
  rbf->load(YAML::Load("{features: [target_distance, rbf], theta: {grasp_pose_left: [1, 2, 3]}}"),
            "weights.yaml");
  // ...and a 1-D θ used for a 3-D parameter is an error naming the file.
  Rng rng(1);
  try {
    rbf->sample(cubeContext("grasp_pose_left"), rng);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("weights.yaml: theta.grasp_pose_left has 3 numbers"),
              std::string::npos)
        << e.what();
  }
}

TEST(LearnedWeights, MalformedFilesAreConfigErrors) {
  auto sampler = makeLearned(kSettings);
  EXPECT_NE(loadError(*sampler, "{theta: {}}").find("missing required key 'features'"),
            std::string::npos);
  EXPECT_NE(loadError(*sampler, "{features: [target_distance, height, rbf], theta: {}, x: 1}")
                .find("unknown key 'x'"),
            std::string::npos);
  EXPECT_NE(loadError(*sampler, "{features: [target_distance, height, rbf], theta: [1]}")
                .find("expected a mapping"),
            std::string::npos);
  // A failed load leaves the weights as they were.
  sampler->setTheta("g", Eigen::VectorXd::Ones(10));
  loadError(*sampler, "{features: [target_distance, height, rbf], theta: {g: [1]}}");
  EXPECT_EQ(*sampler->theta("g"), Eigen::VectorXd::Ones(10));
}

}  // namespace
}  // namespace refinery::learned
