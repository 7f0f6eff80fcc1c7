// `refinery check CONFIG`: reads a run config, creates every plugin it names with its
// settings (so each factory validates its own keys), loads the robot and the problem as
// `run` would (so that what `run` refuses, `check` refuses), binds the first plan to the
// configured samplers, and prints ok or the error.
#include <iostream>
#include <memory>

#include "command.h"
#include "refinery/atomic_file.h"
#include "refinery/collision_world.h"
#include "refinery/deadline.h"
#include "refinery/error.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pddl/task.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"
#include "refinery/task_planner.h"

namespace refinery::app {
namespace {

/// How long `check` lets the task planner look for the first plan.
constexpr double kFirstPlanSeconds = 10.0;

struct CheckOptions {
  std::string config;
  std::string pddl_prefix;  ///< write PREFIX-domain.pddl and PREFIX-problem.pddl when set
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
    case PluginInterface::Domain:
      break;  // a domain needs the robot: checked with it in checkRunnable
  }
}

/// A full run config (robot + domain): everything `run` would load, and the problem it
/// would solve, parsed with the domain.
std::size_t checkRunnable(const RunConfig& config, PluginLoader& loader,
                          const std::string& pddl_prefix) {
  Pipeline pipeline(config, loader);
  pipeline.checkLearnedRulesLoaded();
  pipeline.makeWorld();
  if (config.problem.settings.IsDefined() && !config.problem.settings.IsNull()) {
    // The domain reads and checks the problem (what cannot be reached is an error); the
    // scene's robot section (group states, joints) names parts of the robot model.
    const std::unique_ptr<DomainProblem> problem = pipeline.problem(config.seed);
    problem->initialState();
    const Domain& domain = pipeline.domain();
    const pddl::Task task = pipeline.task(*problem);  // the problem fits its domain's PDDL
    if (!pddl_prefix.empty()) {
      // What the task planner sees, for `refinery plan` or another PDDL planner.
      writeFileAtomically(pddl_prefix + "-domain.pddl", domain.pddlDomain());
      writeFileAtomically(pddl_prefix + "-problem.pddl", task.problemText());
      std::cout << "wrote " << pddl_prefix << "-domain.pddl and " << pddl_prefix
                << "-problem.pddl\n";
    }
    // Binding the first plan is where a parameter type without a sampler shows (a
    // ConfigError, as in `run`). Not finding a plan is no fault of the input: `run`
    // reports it as a result, so it is only a note here.
    try {
      pipeline.bindFirstPlan(*problem, config.seed, Deadline::in(kFirstPlanSeconds));
    } catch (const ConfigError&) {
      throw;
    } catch (const PluginError&) {
      throw;
    } catch (const ModelError&) {
      throw;
    } catch (const PddlError&) {
      throw;
    } catch (const Error& e) {
      std::cerr << "note: " << e.what() << "\n";
    }
    // The reference of a warm start is only made by `train`; its plugin and settings are
    // checked here all the same.
    if (config.training.warm_start.enabled)
      createPlugin(loader, config, config.training.warm_start.sampler);
    // What each parameter type's values mean, as the domain declares it.
    for (const ParameterTypeInfo& t : domain.parameterTypes()) {
      std::string coordinates;
      for (const auto& c : t.coordinates) coordinates += (coordinates.empty() ? "" : ", ") + c;
      std::cout << "parameter type " << t.type << (t.role.empty() ? "" : " (role " + t.role + ")")
                << ": " << (coordinates.empty() ? "coordinates not declared" : coordinates)
                << (t.frame.empty() ? "" : "; " + t.frame) << "\n";
    }
  }
  return config.pluginSpecs().size();
}

int runCheck(const CheckOptions& options) {
  const RunConfig config = RunConfig::load(options.config);
  PluginLoader::Options loader_options;
  loader_options.paths = config.plugin_paths;
  PluginLoader loader(loader_options);
  std::size_t created = 0;
  if (!config.robot.empty()) {
    created = checkRunnable(config, loader, options.pddl_prefix);
  } else {
    for (const auto& spec : config.pluginSpecs()) {
      if (spec.interface == PluginInterface::Domain) continue;
      createPlugin(loader, config, spec);
      ++created;
    }
  }
  std::cout << "ok: " << options.config << " (" << created << " plugin" << (created == 1 ? "" : "s")
            << " created)\n";
  return kExitOk;
}

const RegisterCommand registration(20, [](CLI::App& root) {
  auto options = std::make_shared<CheckOptions>();
  auto* app = root.add_subcommand(
      "check",
      "Validate a run config: every key, every plugin it names with its settings, the robot "
      "and the problem (what `run` would refuse, `check` refuses)");
  app->add_option("config", options->config, "Run config (YAML)")->required();
  app->add_option("--pddl", options->pddl_prefix,
                  "Also write the generated task as PREFIX-domain.pddl and PREFIX-problem.pddl "
                  "(atomically; a config with a robot and a problem)");
  return Command{app, [options] { return runCheck(*options); }};
});

}  // namespace
}  // namespace refinery::app
