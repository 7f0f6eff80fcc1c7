// The `learned` plugin as the run config creates it: strict settings, errors naming the
// file, the line and the valid choices.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "plugin_support.h"
#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"

namespace refinery {
namespace {

PluginPtr<ParameterSampler> makeLearned(
    const std::string& yaml, std::optional<std::vector<std::string>> plan_roles = std::nullopt) {
  PluginLoader loader(test::buildTreePlugins());
  PluginContext context;
  context.config_file = "run.yaml";
  context.key_path = "plugins.samplers.grasp_pose";
  context.plan_roles = std::move(plan_roles);
  return loader.create<ParameterSampler>("learned", YAML::Load(yaml), context);
}

std::string configError(const std::string& yaml) {
  try {
    makeLearned(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LearnedConfig, TheLoadedPluginIsLearnableAndUsesTheConfiguredFeatures) {
  auto sampler = makeLearned(
      "plugin: learned\n"
      "features: [target_distance, {obstruction_distance: {scale: 0.05}}, {rbf: {k: 2}}]\n"
      "metropolis: {burn_in: 20, proposal_scale: 0.1, thin: 2}\n"
      "expectation_samples: 8\n");
  auto* learnable = dynamic_cast<LearnableSampler*>(sampler.get());
  ASSERT_NE(learnable, nullptr);
  const YAML::Node saved = learnable->save();
  EXPECT_EQ(saved["features"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"target_distance", "obstruction_distance", "rbf"}));
  EXPECT_EQ(saved["theta"].size(), 0u);
}

TEST(LearnedConfig, APlanFeatureTheDomainCannotFeedIsRefusedAtConfigTime) {
  // A domain whose steps carry no roles (the SDK's visit domain, say).
  const std::string yaml = "plugin: learned\nfeatures: [target_distance, putdown_alignment]\n";
  try {
    makeLearned(yaml, std::vector<std::string>{});
    FAIL() << "putdown_alignment was accepted for a domain without plan roles";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("run.yaml:2:"), std::string::npos) << message;
    EXPECT_NE(message.find("plugins.samplers.grasp_pose.features"), std::string::npos) << message;
    EXPECT_NE(message.find("'putdown_alignment'"), std::string::npos) << message;
    EXPECT_NE(message.find("role 'object'"), std::string::npos) << message;
  }
  // The pick-place domain's roles feed it; features that read no plan need none.
  EXPECT_NO_THROW(makeLearned(
      yaml, std::vector<std::string>{"object", "arm", "grasp", "place", "base", "support"}));
  EXPECT_NO_THROW(makeLearned("plugin: learned\nfeatures: [target_distance, rbf]\n",
                              std::vector<std::string>{}));
  const std::string base = configError("plugin: learned\nfeatures: [base_alignment]\n");
  EXPECT_EQ(base, "no error");  // no domain (a unit test's context): nothing to check against
}

TEST(LearnedConfig, DefaultsNeedNoSettings) {
  auto sampler = makeLearned("{plugin: learned}");
  auto* learnable = dynamic_cast<LearnableSampler*>(sampler.get());
  ASSERT_NE(learnable, nullptr);
  EXPECT_EQ(learnable->save()["features"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"target_distance", "obstruction_distance",
                                      "obstruction_approach", "height"}));
}

TEST(LearnedConfig, UnknownKeysNameFileLineAndValidKeys) {
  const std::string top = configError("plugin: learned\nburnin: 5\n");
  EXPECT_NE(top.find("run.yaml:2:1: plugins.samplers.grasp_pose: unknown key 'burnin'"),
            std::string::npos)
      << top;
  EXPECT_NE(top.find("expectation_samples, features, metropolis, plugin"), std::string::npos)
      << top;
  const std::string nested = configError("plugin: learned\nmetropolis: {burn_in: 5, step: 1}\n");
  EXPECT_NE(nested.find("run.yaml:2:"), std::string::npos) << nested;
  EXPECT_NE(nested.find("plugins.samplers.grasp_pose.metropolis: unknown key 'step'"),
            std::string::npos)
      << nested;
  EXPECT_NE(nested.find("burn_in, proposal_scale, thin"), std::string::npos) << nested;
}

TEST(LearnedConfig, UnknownFeatureNamesListTheValidOnes) {
  const std::string message =
      configError("plugin: learned\nfeatures:\n  - target_distance\n  - obstacle_distance\n");
  EXPECT_NE(message.find("run.yaml:4:5: plugins.samplers.grasp_pose.features[1]: unknown feature "
                         "'obstacle_distance'"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("valid features: target_distance, obstruction_distance"),
            std::string::npos)
      << message;
}

TEST(LearnedConfig, BadFeatureSettingsAndValuesAreLocated) {
  const std::string rbf = configError("plugin: learned\nfeatures: [{rbf: {k: 3, size: 2}}]\n");
  EXPECT_NE(rbf.find("features[0].rbf: unknown key 'size' (valid keys: k, width)"),
            std::string::npos)
      << rbf;
  const std::string k = configError("plugin: learned\nfeatures: [{rbf: {k: 0}}]\n");
  EXPECT_NE(k.find("run.yaml:2:"), std::string::npos) << k;
  EXPECT_NE(k.find("features[0].rbf.k"), std::string::npos) << k;
  EXPECT_NE(configError("plugin: learned\nmetropolis: {proposal_scale: -1}\n")
                .find("metropolis.proposal_scale: must be a finite number > 0"),
            std::string::npos);
  EXPECT_NE(configError("plugin: learned\nexpectation_samples: 0\n").find("expectation_samples"),
            std::string::npos);
  EXPECT_NE(configError("plugin: learned\nfeatures: [height, height]\n").find("listed twice"),
            std::string::npos);
  EXPECT_NE(configError("plugin: learned\nfeatures: height\n").find("expected a list"),
            std::string::npos);
}

}  // namespace
}  // namespace refinery
