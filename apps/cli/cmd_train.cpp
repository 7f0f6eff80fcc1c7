// `refinery train CONFIG --out WEIGHTS [--seed N] [--time-limit S] [--quiet]`: trains the
// config's learnable samplers by policy gradient (Chitnis et al. 2016, Sec. V-B) and writes the
// weights file.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "learning/training_curves.h"
#include "progress_bar.h"
#include "refinery/atomic_file.h"
#include "refinery/learning/trainer.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"

namespace refinery::app {
namespace {

struct TrainOptions {
  std::string config;
  std::string out;
  std::string plot;
  std::optional<std::uint64_t> seed;
  double time_limit = 0.0;
  bool quiet = false;
};

std::string fixed(double value, int precision) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << value;
  return text.str();
}

int runTrain(const TrainOptions& options) {
  // The weights file the config names may not exist yet: training writes it. Training
  // always starts from theta = 0 (uniform), as in the paper.
  RunConfig config = RunConfig::load(options.config, /*weights_must_exist=*/false);
  config.weights.clear();
  PluginLoader::Options loader_options;
  loader_options.paths = config.plugin_paths;
  PluginLoader loader(loader_options);
  Pipeline pipeline(config, loader);
  Trainer trainer(pipeline);
  const std::uint64_t seed = options.seed.value_or(config.seed);

  const auto& t = config.training;
  ProgressBar bar(std::cerr, t.problems, ProgressBar::isTerminal(stderr), options.quiet);
  bar.update(0, "training");
  const TrainingResult result =
      trainer.train(seed, Deadline::in(options.time_limit), [&](const TrainingProgress& p) {
        bar.update(p.problems_done, p.recent_episodes == 0
                                        ? std::string("no episode yet")
                                        : "mean reward " + fixed(p.recent_mean_reward, 1) +
                                              " (last " + std::to_string(p.recent_episodes) +
                                              " episodes)");
      });
  bar.finish();

  WeightsFile weights = result.weights;
  weights.config = options.config;
  weights.write(options.out);
  if (!options.plot.empty()) {
    writeFileAtomically(
        options.plot, trainingCurvesSvg("Training " + config.file.filename().string() + " (seed " +
                                            std::to_string(seed) + ")",
                                        {""}, {{{"training", trainingCurves(result.episodes)}}}));
  }

  std::cout << "trained " << config.file.string() << " (seed " << seed << ")\n"
            << "  problems:   " << result.problems_done << "/" << t.problems
            << (result.timed_out ? " (stopped by --time-limit)" : "") << "\n"
            << "  resamples:  " << result.stats.resamples << " (L = " << t.samples_per_problem
            << " per problem), " << result.episodes.size()
            << " episodes of epsilon = " << t.episode_length << ", " << result.updates
            << " updates, step size " << t.step_size << "\n"
            << "  samples:    " << result.stats.samples << " (" << result.stats.ik_failures
            << " IK-infeasible), motion-planner calls: " << result.stats.mp_calls << " ("
            << result.stats.mp_failures << " failed)\n"
            << "  mean episode reward: first quarter " << fixed(result.firstQuarterMeanReward(), 2)
            << ", last quarter " << fixed(result.lastQuarterMeanReward(), 2) << "\n"
            << "  time:       " << ProgressBar::formatSeconds(result.wall_time_s) << "\n";
  if (t.warm_start.enabled) {
    std::cout << "  warm start: " << result.warm_start_problems << " problems refined by "
              << t.warm_start.sampler.plugin << ", " << result.warm_start_examples
              << " contexts fitted (l2 " << t.warm_start.l2 << ")\n";
    for (const auto& line : result.warm_start_fits) std::cout << "    " << line << "\n";
  }
  if (!result.weights.rules.empty()) {
    std::cout << "  rules:      fitted from " << result.weights.rules.refinements
              << " refinements of " << result.rule_problems_done << " problems\n";
    for (const auto& line : result.weights.rules.summary()) std::cout << "    " << line << "\n";
  }
  std::cout << "  weights:    " << options.out << "\n";
  if (!options.plot.empty()) std::cout << "  curves:     " << options.plot << "\n";
  return kExitOk;
}

const RegisterCommand registration(45, [](CLI::App& root) {
  auto options = std::make_shared<TrainOptions>();
  auto* app = root.add_subcommand(
      "train", "Train the config's learned samplers by policy gradient and write their weights");
  app->add_option("config", options->config, "Run config (YAML) with learned samplers")->required();
  app->add_option("--out", options->out, "Write the weights file here (atomically)")->required();
  app->add_option("--seed", options->seed,
                  "Training seed: the problems' seeds derive from it (default: the config's)");
  app->add_option("--time-limit", options->time_limit,
                  "Stop training after this many seconds (the weights so far are written)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--plot", options->plot,
                  "Draw the training curves (reward, MP calls and valid refinements per "
                  "episode) as SVG into this file (atomically)");
  app->add_flag("--quiet", options->quiet, "No progress bar");
  return Command{app, [options] { return runTrain(*options); }};
});

}  // namespace
}  // namespace refinery::app
