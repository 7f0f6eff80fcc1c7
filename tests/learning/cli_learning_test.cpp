// `refinery train`, `refinery run --weights` and `refinery plot-sampler` end to end on a
// small training config (scenario 1, 3 problems): exit codes, the weights file, the SVG.
#include <gtest/gtest.h>

#include <fstream>

#include "refinery/learning/weights_file.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

/// Scenario 1 with learned grasp and putdown samplers and a short training.
fs::path writeConfig(const fs::path& dir, const std::string& extra = "") {
  const fs::path examples = test::sourceDir() / "examples";
  const fs::path config = dir / "learned.yaml";
  std::ofstream(config)
      << "robot: " << (examples / "models/pr2_lite/pr2_lite.urdf").string() << "\n"
      << "domain: {plugin: pick_place}\n"
      << "problem: {scenario: paper, number: 1}\n"
      << "plugin_paths: [" << REFINERY_PLUGIN_DIR << "]\n"
      << "plugins:\n"
      << "  motion_planner: {plugin: ompl, planner: RRTConnect, time_limit: 1.0}\n"
      << "  collision_world: {plugin: bullet, padding: 0.004}\n"
      << "  samplers:\n"
      << "    grasp_pose: {plugin: learned, features: [target_distance, "
         "obstruction_distance, height]}\n"
      << "    putdown_pose: {plugin: learned, features: [target_distance, height]}\n"
      << "    base_pose: {plugin: baseline}\n"
      << "training: {problems: 3, samples_per_problem: 8, episode_length: 4}\n"
      << extra;
  return config;
}

std::string cli() {
  return test::cliPath().string();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CliLearning, TrainRunWithWeightsAndPlotTheHistory) {
  const fs::path dir = test::scratchDir("cli-learning", "train");
  const fs::path config = writeConfig(dir);
  const fs::path weights = dir / "w.yaml";
  const auto train = test::runCommand(cli() + " train '" + config.string() + "' --out '" +
                                      weights.string() + "' --seed 5");
  ASSERT_EQ(train.exit_code, 0) << train.output;
  EXPECT_NE(train.output.find("problems:   3/3"), std::string::npos) << train.output;
  EXPECT_NE(train.output.find("3/3"), std::string::npos) << train.output;  // the progress bar
  EXPECT_NE(train.output.find("weights:    " + weights.string()), std::string::npos);
  const WeightsFile w = WeightsFile::read(weights);
  EXPECT_EQ(w.seed, 5u);
  EXPECT_EQ(w.training.problems, 3);
  EXPECT_EQ(w.samplers.count("grasp_pose"), 1u);
  EXPECT_EQ(w.samplers.count("base_pose"), 0u);  // not learnable
  ASSERT_GE(w.history.size(), 2u);
  EXPECT_EQ(w.history.front().problems_done, 0);
  EXPECT_EQ(w.history.back().problems_done, 3);
  // Trained: some theta of the grasp sampler is no longer zero.
  bool moved = false;
  for (const auto& entry : w.samplers.at("grasp_pose")["theta"])
    for (const auto& x : entry.second) moved = moved || x.as<double>() != 0.0;
  EXPECT_TRUE(moved);

  const auto run = test::runCommand(cli() + " run '" + config.string() + "' --weights '" +
                                    weights.string() + "' --seed 2");
  EXPECT_EQ(run.exit_code, 0) << run.output;  // scenario 1 solves with the trained weights
  EXPECT_NE(run.output.find("final refinement"), std::string::npos) << run.output;

  const fs::path svg = dir / "history.svg";
  const auto plot = test::runCommand(cli() + " plot-sampler '" + config.string() + "' --weights '" +
                                     weights.string() + "' --parameter grasp_pose_left --svg '" +
                                     svg.string() + "' --history --cells 8");
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  const std::string text = test::readTextFile(svg);
  EXPECT_EQ(count(text, "class=\"panel\""), w.history.size());
  EXPECT_EQ(count(text, "class=\"cell\""), 64u * w.history.size());
  EXPECT_NE(text.find("data-name=\"can1\""), std::string::npos);  // the target is drawn
  EXPECT_NE(text.find("movable obstruction"), std::string::npos);
  EXPECT_NE(text.find("class=\"table\""), std::string::npos);

  const fs::path one = dir / "one.svg";
  const auto single = test::runCommand(
      cli() + " plot-sampler '" + config.string() + "' --weights '" + weights.string() +
      "' --parameter putdown_pose_left --svg '" + one.string() + "' --cells 8");
  ASSERT_EQ(single.exit_code, 0) << single.output;
  EXPECT_EQ(count(test::readTextFile(one), "class=\"panel\""), 1u);

  const auto unknown = test::runCommand(
      cli() + " plot-sampler '" + config.string() + "' --weights '" + weights.string() +
      "' --parameter elbow --svg '" + (dir / "x.svg").string() + "'");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("grasp_pose_left"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("putdown_pose_left"), std::string::npos) << unknown.output;
  EXPECT_FALSE(fs::exists(dir / "x.svg"));

  const auto hand_coded = test::runCommand(
      cli() + " plot-sampler '" + config.string() + "' --weights '" + weights.string() +
      "' --parameter base_pose --svg '" + (dir / "y.svg").string() + "'");
  EXPECT_EQ(hand_coded.exit_code, 2) << hand_coded.output;
}

/// The content of the first `<text ...>CONTENT</text>` at or after `from`; moves `from` past it.
std::string textAfter(const std::string& svg, std::size_t& from) {
  const std::size_t open = svg.find("<text", from);
  if (open == std::string::npos) return "";
  const std::size_t start = svg.find('>', open) + 1;
  const std::size_t end = svg.find("</text>", start);
  from = end;
  return svg.substr(start, end - start);
}

// The one-panel picture of scenario 1's grasp_pose_left used to cut its title and subtitle
// off at the right edge: the page must be wide enough for both at a common sans-serif's
// average character width (0.6 em bold, 0.55 em regular).
bool anyNonZero(const YAML::Node& saved) {
  for (const auto& entry : saved["theta"])
    for (const auto& x : entry.second)
      if (x.as<double>() != 0.0) return true;
  return false;
}

TEST(CliLearning, AWarmStartFitsThetaBeforePolicyGradient) {
  const fs::path dir = test::scratchDir("cli-learning", "warm");
  const fs::path config = writeConfig(dir);
  std::string text = test::readTextFile(config);
  const std::string from = "training: {";
  text.replace(text.find(from), from.size(),
               "training: {warm_start: {sampler: {plugin: baseline}, problems: 2}, ");
  std::ofstream(config) << text;
  const fs::path weights = dir / "w.yaml";
  const fs::path curves = dir / "curves.svg";
  const auto train =
      test::runCommand(cli() + " train '" + config.string() + "' --out '" + weights.string() +
                       "' --seed 5 --quiet --plot '" + curves.string() + "'");
  ASSERT_EQ(train.exit_code, 0) << train.output;
  EXPECT_NE(train.output.find("warm start: 2 problems refined by baseline"), std::string::npos)
      << train.output;
  // --plot: the three curves (reward, MP calls, valid refinements), over every episode.
  const std::string svg = test::readTextFile(curves);
  EXPECT_EQ(count(svg, "class=\"curve\""), 3u) << svg.substr(0, 400);
  EXPECT_NE(train.output.find("curves:     " + curves.string()), std::string::npos);
  const std::size_t at = train.output.find(" episodes of epsilon");
  ASSERT_NE(at, std::string::npos) << train.output;
  const std::size_t start = train.output.rfind(' ', at - 1) + 1;
  const std::string episodes = train.output.substr(start, at - start);
  EXPECT_NE(svg.find(">" + episodes + " episodes</text>"), std::string::npos) << episodes;
  EXPECT_NE(train.output.find("grasp_pose_left: "), std::string::npos) << train.output;
  const WeightsFile w = WeightsFile::read(weights);
  EXPECT_TRUE(w.training.warm_start.enabled);
  EXPECT_EQ(w.training.warm_start.problems, 2);
  EXPECT_EQ(w.training.warm_start.sampler.plugin, "baseline");
  // The first snapshot is taken after the warm start: theta is fitted, not zero, before
  // any policy-gradient step.
  ASSERT_GE(w.history.size(), 2u);
  EXPECT_EQ(w.history.front().problems_done, 0);
  EXPECT_TRUE(anyNonZero(w.history.front().samplers.at("grasp_pose")));

  // Without it, training starts from theta = 0.
  const fs::path plain = dir / "plain.yaml";
  const auto cold = test::runCommand(
      cli() + " train '" + writeConfig(test::scratchDir("cli-learning", "cold")).string() +
      "' --out '" + plain.string() + "' --seed 5 --quiet");
  ASSERT_EQ(cold.exit_code, 0) << cold.output;
  EXPECT_EQ(cold.output.find("warm start"), std::string::npos) << cold.output;
  EXPECT_FALSE(anyNonZero(WeightsFile::read(plain).history.front().samplers.at("grasp_pose")));
}

TEST(CliLearning, PlotSamplerPageFitsItsTitleAndSubtitle) {
  const fs::path dir = test::scratchDir("cli-learning", "title");
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1_learned.yaml";
  const fs::path svg = dir / "grasp.svg";
  const auto plot =
      test::runCommand(cli() + " plot-sampler '" + config.string() +
                       "' --parameter grasp_pose_left --svg '" + svg.string() + "' --cells 8");
  ASSERT_EQ(plot.exit_code, 0) << plot.output;
  const std::string text = test::readTextFile(svg);
  const std::size_t width_at = text.find("width=\"", text.find("<svg"));
  const double width = std::stod(text.substr(width_at + 7));
  std::size_t at = 0;
  const std::string title = textAfter(text, at);
  const std::string subtitle = textAfter(text, at);
  ASSERT_NE(title.find("grasp_pose_left"), std::string::npos) << text.substr(0, 800);
  ASSERT_NE(subtitle.find("scenario1_learned.yaml"), std::string::npos) << subtitle;
  const double left = 16.0;  // where both lines start
  EXPECT_GE(width, left + 0.6 * 16.0 * static_cast<double>(title.size())) << title;
  EXPECT_GE(width, left + 0.55 * 12.0 * static_cast<double>(subtitle.size())) << subtitle;
}

TEST(CliLearning, TimeLimitStopsTrainingAndStillWritesTheWeights) {
  const fs::path dir = test::scratchDir("cli-learning", "time-limit");
  const fs::path config = writeConfig(dir);
  const fs::path weights = dir / "w.yaml";
  const auto train = test::runCommand(cli() + " train '" + config.string() + "' --out '" +
                                      weights.string() + "' --time-limit 0.001 --quiet");
  ASSERT_EQ(train.exit_code, 0) << train.output;
  EXPECT_NE(train.output.find("stopped by --time-limit"), std::string::npos) << train.output;
  EXPECT_EQ(train.output.find("3/3"), std::string::npos) << train.output;  // neither done nor a bar
  const WeightsFile w = WeightsFile::read(weights);
  ASSERT_FALSE(w.history.empty());
  EXPECT_LT(w.history.back().problems_done, 3);
}

TEST(CliLearning, BadInputExitsWithTwo) {
  const fs::path dir = test::scratchDir("cli-learning", "bad");
  const fs::path config = writeConfig(dir);
  const fs::path baseline = test::sourceDir() / "examples/pick_place/scenario1.yaml";
  const auto no_learnable = test::runCommand(cli() + " train '" + baseline.string() + "' --out '" +
                                             (dir / "w.yaml").string() + "' --quiet");
  EXPECT_EQ(no_learnable.exit_code, 2) << no_learnable.output;
  EXPECT_NE(no_learnable.output.find("learnable"), std::string::npos) << no_learnable.output;
  EXPECT_FALSE(fs::exists(dir / "w.yaml"));

  const auto no_out = test::runCommand(cli() + " train '" + config.string() + "'");
  EXPECT_EQ(no_out.exit_code, 2) << no_out.output;

  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "format: refinery-weights\nversion: 7\n";
  const auto run =
      test::runCommand(cli() + " run '" + config.string() + "' --weights '" + bad.string() + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("version 7"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(bad.string()), std::string::npos) << run.output;

  // A config naming a weights file with other features: the run refuses it.
  const fs::path other = writeConfig(test::scratchDir("cli-learning", "other"));
  std::string text = test::readTextFile(other);
  text.replace(text.find("features: [target_distance, height]"),
               std::string("features: [target_distance, height]").size(), "features: [height]");
  std::ofstream(other) << text;
  const fs::path weights = dir / "trained.yaml";
  ASSERT_EQ(test::runCommand(cli() + " train '" + config.string() + "' --out '" + weights.string() +
                             "' --quiet")
                .exit_code,
            0);
  const auto mismatch = test::runCommand(cli() + " run '" + other.string() + "' --weights '" +
                                         weights.string() + "'");
  EXPECT_EQ(mismatch.exit_code, 2) << mismatch.output;
  EXPECT_NE(mismatch.output.find("only in the file: [target_distance]"), std::string::npos)
      << mismatch.output;
}

TEST(CliLearning, PlotSamplerDefaultsToTheConfigsWeights) {
  const fs::path dir = test::scratchDir("cli-learning", "plot-default");
  const fs::path weights = dir / "trained.yaml";
  const fs::path trained_config = writeConfig(dir, "weights: trained.yaml\n");
  const fs::path plain_config = writeConfig(test::scratchDir("cli-learning", "plot-none"));
  ASSERT_EQ(test::runCommand(cli() + " train '" + plain_config.string() + "' --out '" +
                             weights.string() + "' --quiet")
                .exit_code,
            0);
  const auto plot =
      test::runCommand(cli() + " plot-sampler '" + trained_config.string() +
                       "' --parameter grasp_pose_left --svg '" + (dir / "p.svg").string() + "'");
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_NE(test::readTextFile(dir / "p.svg").find("trained.yaml"), std::string::npos);

  const auto none =
      test::runCommand(cli() + " plot-sampler '" + plain_config.string() +
                       "' --parameter grasp_pose_left --svg '" + (dir / "q.svg").string() + "'");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("names no weights file"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "q.svg"));
}

}  // namespace
}  // namespace refinery
