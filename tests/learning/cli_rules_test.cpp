// The learned refinement rules end to end (`refinery train`, `refinery run`) on a short
// training of paper scenario 4: training with them trains the samplers exactly as without
// and adds the fitted rules; switched off they give the runs of weights without rules
// exactly; a learned rule without fitted rules is a located error.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "refinery/learning/weights_file.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

/// Scenario 4 with learned grasp and putdown samplers, a short training, and `refinement`.
fs::path writeConfig(const fs::path& dir, const std::string& name, const std::string& refinement,
                     const std::string& weights = "") {
  const fs::path examples = test::sourceDir() / "examples";
  const fs::path config = dir / name;
  std::ofstream(config)
      << "robot: " << (examples / "models/pr2_lite/pr2_lite.urdf").string() << "\n"
      << "domain: {plugin: pick_place}\n"
      << "problem: {scenario: paper, number: 4}\n"
      << "plugin_paths: [" << REFINERY_PLUGIN_DIR << "]\n"
      << "plugins:\n"
      << "  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000}\n"
      << "  collision_world: {plugin: bullet, padding: 0.004}\n"
      << "  samplers:\n"
      << "    grasp_pose: {plugin: learned, features: [target_distance, obstruction_distance, "
         "height]}\n"
      << "    putdown_pose: {plugin: learned, features: [target_distance, "
         "obstruction_distance, height]}\n"
      << "    base_pose: {plugin: baseline}\n"
      << "refinement: {algorithm: randomized, max_iterations: 100" << refinement << "}\n"
      << "training: {problems: 3, samples_per_problem: 8, episode_length: 4, rule_problems: 6}\n"
      << (weights.empty() ? "" : "weights: " + weights + "\n");
  return config;
}

std::string cli() {
  return test::cliPath().string();
}

std::string dump(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

/// `refinery run` of `config` with seed `seed`, without the times it measured.
std::string runText(const fs::path& config, int seed, int* exit_code = nullptr) {
  const auto run =
      test::runCommand(cli() + " run '" + config.string() + "' --seed " + std::to_string(seed));
  if (exit_code != nullptr) *exit_code = run.exit_code;
  std::string text;
  std::istringstream lines(run.output);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("wall time", 0) != 0)
      text += std::regex_replace(line, std::regex(R"(\([0-9.]+ s\))"), "(time)") + "\n";
  return text;
}

TEST(CliRules, FittedAfterTheSamplersAndSwitchedOffTheRunsOfToday) {
  const fs::path dir = test::scratchDir("cli-rules", "fit");
  const fs::path plain_weights = dir / "plain.yaml", rules_weights = dir / "rules.yaml";
  const fs::path plain = writeConfig(dir, "plain.yaml.cfg", "");
  const fs::path learned =
      writeConfig(dir, "learned.cfg", ", return_rule: learned, resample_rule: learned");
  for (const auto& [config, weights] :
       {std::pair{plain, plain_weights}, {learned, rules_weights}}) {
    const auto train = test::runCommand(cli() + " train '" + config.string() + "' --out '" +
                                        weights.string() + "' --seed 3 --quiet");
    ASSERT_EQ(train.exit_code, 0) << train.output;
    EXPECT_EQ(train.output.find("rules:") != std::string::npos, config == learned) << train.output;
  }
  const WeightsFile a = WeightsFile::read(plain_weights), b = WeightsFile::read(rules_weights);
  EXPECT_TRUE(a.rules.empty());
  ASSERT_FALSE(b.rules.empty());
  EXPECT_GE(b.rules.refinements, 6);  // one per rule problem at least
  EXPECT_FALSE(b.rules.resample.empty());
  ASSERT_EQ(a.samplers.size(), b.samplers.size());
  for (const auto& [key, node] : a.samplers) EXPECT_EQ(dump(node), dump(b.samplers.at(key))) << key;

  // Switched off (the keys say fixed and uniform), the rules in the file change nothing.
  const fs::path today = writeConfig(dir, "today.cfg", "", plain_weights.string());
  const fs::path off = writeConfig(dir, "off.cfg", ", return_rule: fixed, resample_rule: uniform",
                                   rules_weights.string());
  const fs::path on = writeConfig(dir, "on.cfg", ", return_rule: learned, resample_rule: learned",
                                  rules_weights.string());
  int solved_on = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    int code_today = -1, code_on = -1;
    const std::string text = runText(today, seed, &code_today);
    EXPECT_NE(code_today, 2) << text;
    EXPECT_EQ(runText(off, seed), text) << "seed " << seed;
    runText(on, seed, &code_on);
    EXPECT_NE(code_on, 2);
    solved_on += code_on == 0 ? 1 : 0;
  }
  EXPECT_GE(solved_on, 2);
}

TEST(CliRules, ALearnedRuleWithoutFittedRulesIsALocatedError) {
  const fs::path dir = test::scratchDir("cli-rules", "errors");
  const fs::path learned = writeConfig(dir, "learned.cfg", ", return_rule: learned");
  int code = -1;
  std::string text = runText(learned, 1, &code);
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("learned.cfg: refinement.return_rule: learned needs a weights file"),
            std::string::npos)
      << text;
  // A weights file trained without the rules.
  const fs::path plain = writeConfig(dir, "plain.cfg", "");
  const fs::path weights = dir / "plain-weights.yaml";
  ASSERT_EQ(test::runCommand(cli() + " train '" + plain.string() + "' --out '" + weights.string() +
                             "' --quiet")
                .exit_code,
            0);
  const fs::path with_weights =
      writeConfig(dir, "with.cfg", ", resample_rule: learned", weights.string());
  text = runText(with_weights, 1, &code);
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("plain-weights.yaml: no refinement_rules"), std::string::npos) << text;
  EXPECT_NE(text.find("refinement.resample_rule"), std::string::npos) << text;
  // A bad choice names the key and the choices.
  const fs::path typo = writeConfig(dir, "typo.cfg", ", return_rule: sometimes");
  text = runText(typo, 1, &code);
  EXPECT_EQ(code, 2) << text;
  EXPECT_NE(text.find("return_rule"), std::string::npos) << text;
  EXPECT_NE(text.find("learned"), std::string::npos) << text;
}

}  // namespace
}  // namespace refinery
