// `refinery run CONFIG [--seed N] [--json FILE] [--validate-with PLUGIN] [--svg FILE]
//  [--html FILE] [--time-limit S] [--weights WEIGHTS]`: one run of the TAMP loop, in the config's
//  domain.
#include <iostream>
#include <memory>

#include "command.h"
#include "pictures/replay/replay_page.h"
#include "pictures/replay/sample_recorder.h"
#include "pictures/svg_render.h"
#include "refinery/arms.h"
#include "refinery/atomic_file.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"
#include "run_output.h"

namespace refinery::cli {
namespace {

struct RunOptions {
  std::string config;
  std::optional<std::uint64_t> seed;
  std::string json;
  std::string validate_with;
  std::string svg;
  std::string html;
  double time_limit = 0.0;
  std::string weights;
};

int runRun(const RunOptions& options) {
  // --time-limit bounds the whole command: loading the robot, the plugins and the problem
  // count against it too.
  const Deadline deadline = Deadline::in(options.time_limit);
  RunConfig config =
      RunConfig::load(options.config, /*weights_must_exist=*/options.weights.empty());
  if (!options.weights.empty()) config.weights = options.weights;
  PluginLoader::Options loader_options;
  loader_options.paths = config.plugin_paths;
  PluginLoader loader(loader_options);
  Pipeline pipeline(config, loader);
  const std::uint64_t seed = options.seed.value_or(config.seed);
  const std::unique_ptr<DomainProblem> problem = pipeline.problem(seed);
  // The replay shows rejected samples: record them (observing changes nothing in the run).
  SampleRecorder recorder;
  const RunOutcome outcome =
      pipeline.run(*problem, seed, deadline, options.html.empty() ? nullptr : &recorder);
  printRun(std::cout, outcome);

  nlohmann::json json = runJson(outcome, seed);
  if (!options.validate_with.empty()) {
    const RunValidation validation =
        validateRun(pipeline, *problem, outcome, options.validate_with);
    std::cout << "validated with " << options.validate_with << ": "
              << (validation.validated ? "yes" : "no") << " (" << validation.detail << ")\n";
    addValidationJson(json, options.validate_with, validation);
  }
  if (!options.json.empty()) writeFileAtomically(options.json, json.dump(2) + "\n");
  const std::string description = problem->description();
  const std::string subtitle = (description.empty() ? "" : description + "  \xc2\xb7  ") +
                               options.config + "  \xc2\xb7  run seed " + std::to_string(seed);
  if (!options.svg.empty()) {
    SvgRenderOptions svg_options = svgOptionsFor(problem->pictureHints());
    svg_options.subtitle = subtitle;
    writeFileAtomically(options.svg, renderRunSvg(outcome, *pipeline.robot(),
                                                  findArms(*pipeline.robot()), svg_options));
  }
  if (!options.html.empty()) {
    writeFileAtomically(options.html,
                        renderRunReplay(pipeline, *problem, outcome, seed, &recorder, subtitle));
  }
  return outcome.solved ? kExitOk : kExitNoSolution;
}

const RegisterCommand registration(40, [](CLI::App& root) {
  auto options = std::make_shared<RunOptions>();
  auto* app = root.add_subcommand(
      "run", "Plan, refine and replan one problem of a run config, in its domain");
  app->add_option("config", options->config, "Run config (YAML)")->required();
  app->add_option("--seed", options->seed, "Seed of the run (default: the config's seed)");
  app->add_option("--json", options->json, "Write the run as JSON to this file (atomically)");
  app->add_option("--validate-with", options->validate_with,
                  "Re-check every final trajectory densely in this collision plugin (e.g. fcl)");
  app->add_option("--svg", options->svg,
                  "Draw the run from above as SVG into this file (atomically): scene, robot, "
                  "sampled values, tool-frame paths");
  app->add_option("--html", options->html,
                  "Write a 3-D replay of the run as one self-contained HTML page into this file "
                  "(atomically; docs/viewer.md)");
  app->add_option("--time-limit", options->time_limit,
                  "Bound the whole run, in seconds (default: the config's)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--weights", options->weights,
                  "Trained weights for the learned samplers (`refinery train --out`), in place "
                  "of the config's `weights:`")
      ->check(CLI::ExistingFile);
  return Command{app, [options] { return runRun(*options); }};
});

}  // namespace
}  // namespace refinery::cli
