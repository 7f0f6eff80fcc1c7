// `refinery check CONFIG`: reads a run config, creates every plugin it names with its
// settings (so each factory validates its own keys), and prints ok or the first error.
#include <iostream>
#include <memory>

#include "command.h"
#include "refinery/collision_world.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"
#include "refinery/task_planner.h"

namespace refinery::cli {
namespace {

struct CheckOptions {
  std::string config;
};

void createPlugin(PluginLoader& loader, const RunConfig& config, const PluginSpec& spec) {
  const PluginContext context = config.contextFor(spec);
  switch (spec.interface) {
    case PluginInterface::TaskPlanner:
      loader.create<TaskPlanner>(spec.plugin, spec.settings, context);
      break;
    case PluginInterface::MotionPlanner:
      loader.create<MotionPlanner>(spec.plugin, spec.settings, context);
      break;
    case PluginInterface::CollisionWorld:
      loader.create<CollisionWorld>(spec.plugin, spec.settings, context);
      break;
    case PluginInterface::Sampler:
      loader.create<ParameterSampler>(spec.plugin, spec.settings, context);
      break;
  }
}

int runCheck(const CheckOptions& options) {
  const RunConfig config = RunConfig::load(options.config);
  PluginLoader::Options loader_options;
  loader_options.paths = config.plugin_paths;
  PluginLoader loader(loader_options);
  const auto specs = config.pluginSpecs();
  for (const auto& spec : specs) createPlugin(loader, config, spec);
  std::cout << "ok: " << options.config << " (" << specs.size() << " plugin"
            << (specs.size() == 1 ? "" : "s") << " created)\n";
  return kExitOk;
}

const RegisterCommand registration(20, [](CLI::App& root) {
  auto options = std::make_shared<CheckOptions>();
  auto* app = root.add_subcommand(
      "check", "Validate a run config: every key, and every plugin it names with its settings");
  app->add_option("config", options->config, "Run config (YAML)")->required();
  return Command{app, [options] { return runCheck(*options); }};
});

}  // namespace
}  // namespace refinery::cli
