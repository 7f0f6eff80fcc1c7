// `refinery run CONFIG [--seed N] [--json FILE] [--validate-with PLUGIN] [--svg FILE]
//  [--html FILE] [--time-limit S] [--weights WEIGHTS]`: one run of the TAMP loop, in the config's
//  domain.
#include <iostream>
#include <memory>

#include "command.h"
#include "refinery/atomic_file.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"
#include "run_output.h"
#include "run_problem.h"

namespace refinery::app {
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
  RunRequest request;
  request.seed = options.seed;
  request.validate_with = options.validate_with;
  request.record_samples = !options.html.empty();  // the replay shows rejected samples
  request.config_label = options.config;
  ProblemRun run(config, loader, request, deadline);
  printRun(std::cout, run.outcome());
  if (!run.outcome().solved && run.failures().total() > 0) {
    std::cout << "failed steps (" << run.failures().total()
              << " failures in all refinements; the most frequent):\n"
              << failureSummary(run.failures(), 5);
  }
  if (run.validation()) {
    std::cout << "validated with " << options.validate_with << ": "
              << (run.validation()->validated ? "yes" : "no") << " (" << run.validation()->detail
              << ")\n";
  }
  if (!options.json.empty()) writeFileAtomically(options.json, run.json().dump(2) + "\n");
  if (!options.svg.empty()) writeFileAtomically(options.svg, run.svg());
  if (!options.html.empty()) writeFileAtomically(options.html, run.replayHtml());
  return run.outcome().solved ? kExitOk : kExitNoSolution;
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
}  // namespace refinery::app
