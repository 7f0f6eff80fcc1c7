// `refinery plot-sampler CONFIG --weights WEIGHTS --parameter TYPE --svg FILE [--history]
//  [--seed N]`: draws a learned sampler's density over its parameter's bounds, from above,
// in the config's problem (the paper's Figures 2 and 3).
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "command.h"
#include "pictures/density_plot.h"
#include "refinery/atomic_file.h"
#include "refinery/error.h"
#include "refinery/learning/weights_file.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"

namespace refinery::app {
namespace {

struct PlotOptions {
  std::string config;
  std::string weights;
  std::string parameter;
  std::string svg;
  bool history = false;
  std::optional<std::uint64_t> seed;
  int cells = 40;
};

std::string fixed(double value) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << value;
  return text.str();
}

int runPlot(const PlotOptions& options) {
  RunConfig config = RunConfig::load(options.config, /*weights_must_exist=*/false);
  // Without --weights, the file the config names (what `refinery run` would use).
  if (!options.weights.empty()) config.weights = options.weights;
  if (config.weights.empty()) {
    throw ConfigError(options.config +
                      ": names no weights file; give one with --weights (`refinery train --out`)");
  }
  const std::string weights_path = config.weights.string();
  const WeightsFile weights = WeightsFile::read(weights_path);
  PluginLoader::Options loader_options;
  loader_options.paths = config.plugin_paths;
  PluginLoader loader(loader_options);
  Pipeline pipeline(config, loader);  // loads the weights into the learned samplers
  const std::uint64_t seed = options.seed.value_or(config.seed);
  const std::unique_ptr<DomainProblem> problem = pipeline.problem(seed);
  FirstPlan bound = pipeline.bindFirstPlan(*problem, seed, Deadline::in(60.0));
  BoundPlan& refinement = *bound.bound;

  const auto& params = refinement.parameters();
  std::set<std::string> types;
  int chosen = -1;
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (params[p].fixed) continue;
    types.insert(params[p].type);
    if (chosen < 0 && params[p].type == options.parameter) chosen = static_cast<int>(p);
  }
  if (chosen < 0) {
    std::string valid;
    for (const auto& t : types) valid += (valid.empty() ? "" : ", ") + t;
    throw ConfigError("--parameter: no parameter of type '" + options.parameter +
                      "' in the plan of " + problem->description() + " (valid types: " + valid +
                      ")");
  }
  const auto sampler_it = pipeline.samplers().find(options.parameter);
  auto* sampler = sampler_it == pipeline.samplers().end()
                      ? nullptr
                      : dynamic_cast<LearnableSampler*>(sampler_it->second);
  if (sampler == nullptr) {
    throw ConfigError(config.file.string() + ": the sampler of '" + options.parameter +
                      "' is not a learned sampler; there is no density to draw");
  }
  // Features of the other parameters need values: give every parameter one, as the start
  // of a refinement does.
  Rng rng = Rng(seed).fork("plot");
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (!params[p].fixed) refinement.sample(static_cast<int>(p), rng);
  }
  const SampleContext context = refinement.sampleContext(chosen);

  std::vector<DensityPanel> panels;
  if (options.history) {
    if (weights.history.empty()) throw ConfigError(weights_path + ": history: no snapshots");
    for (const auto& snapshot : weights.history) {
      WeightsFile at = weights;
      at.samplers = snapshot.samplers;
      loadWeights(
          at, weights_path + " (history, " + std::to_string(snapshot.problems_done) + " problems)",
          pipeline.samplersByKey());
      DensityPanel panel;
      panel.title = "after " + std::to_string(snapshot.problems_done) + " problem" +
                    (snapshot.problems_done == 1 ? "" : "s");
      panel.note = snapshot.problems_done == 0
                       ? "theta = 0 (uniform)"
                       : "mean episode reward " + fixed(snapshot.mean_reward);
      panel.grid = evaluateDensity(*sampler, context, options.cells);
      panels.push_back(std::move(panel));
    }
  } else {
    DensityPanel panel;
    panel.title = "trained (" + std::to_string(weights.training.problems) + " problems)";
    panel.note = weights_path;
    panel.grid = evaluateDensity(*sampler, context, options.cells);
    panels.push_back(std::move(panel));
  }
  DensityPlotOptions plot;
  plot.title = "learned density of " + options.parameter + " (" + context.parameter + ", target " +
               context.target + ")";
  plot.subtitle = problem->description() + "  \xc2\xb7  " + options.config;
  writeFileAtomically(options.svg, renderDensitySvg(context, panels, plot));
  std::cout << "wrote " << options.svg << ": " << panels.size() << " panel"
            << (panels.size() == 1 ? "" : "s") << " of " << options.parameter << " ("
            << context.parameter << ")\n";
  return kExitOk;
}

const RegisterCommand registration(47, [](CLI::App& root) {
  auto options = std::make_shared<PlotOptions>();
  auto* app = root.add_subcommand(
      "plot-sampler", "Draw a learned sampler's density over its bounds, from above, as SVG");
  app->add_option("config", options->config, "Run config (YAML) with learned samplers")->required();
  app->add_option("--weights", options->weights,
                  "Weights file (`refinery train --out`; default: the config's `weights:`)")
      ->check(CLI::ExistingFile);
  app->add_option("--parameter", options->parameter, "Parameter type to draw, e.g. grasp_pose_left")
      ->required();
  app->add_option("--svg", options->svg, "Write the picture here (atomically)")->required();
  app->add_flag("--history", options->history,
                "One panel per training snapshot stored in the weights file, side by side");
  app->add_option("--seed", options->seed, "Seed of the problem drawn (default: the config's)");
  app->add_option("--cells", options->cells, "Grid cells per axis (default 40)")
      ->check(CLI::Range(4, 200));
  return Command{app, [options] { return runPlot(*options); }};
});

}  // namespace
}  // namespace refinery::app
