// `refinery plan DOMAIN PROBLEM`: solves a PDDL task with a task-planner plugin and prints
// the plan in IPC format. Exit 0 with a plan, 1 when unsolvable or out of time, 2 for bad
// input (a PddlError from the parser, a missing plugin, a planner error).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "plan_output.h"
#include "refinery/atomic_file.h"
#include "refinery/default_config.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/plugin_loader.h"
#include "refinery/task_planner.h"

namespace refinery::app {
namespace {

struct PlanOptions {
  std::string domain;
  std::string problem;
  std::string planner = defaultPlugin("task_planner");  // examples/defaults.yaml
  std::string out;
  bool json = false;
  double time_limit = 0.0;  // seconds, <= 0: none
  std::string settings;     // the planner's settings as a YAML map, e.g. "{ehc: false}"
};

std::string costText(double cost) {
  std::ostringstream s;
  if (std::floor(cost) == cost && std::fabs(cost) < 1e15) {
    s << static_cast<long long>(cost);
  } else {
    s << cost;
  }
  return s.str();
}

TaskPlanResult solve(const PlanOptions& options, const pddl::Task& task) {
  const Deadline deadline = Deadline::in(options.time_limit);
  PluginLoader loader;
  PluginContext context;
  context.key_path = "--planner " + options.planner;
  YAML::Node settings(YAML::NodeType::Map);
  if (!options.settings.empty()) {
    try {
      settings = YAML::Load(options.settings);
    } catch (const YAML::Exception& e) {
      throw ConfigError("--settings: not YAML: " + e.msg);
    }
    if (!settings.IsMap())
      throw ConfigError("--settings: expected a YAML map, e.g. '{ehc: false}'");
    context.key_path = "--settings";
  }
  auto planner = loader.create<TaskPlanner>(options.planner, settings, context);
  return planner->plan(task, deadline);
}

int runPlan(const PlanOptions& options) {
  const pddl::Task task = pddl::Task::fromFiles(options.domain, options.problem);
  const TaskPlanResult result = solve(options, task);

  std::string plan_text;
  for (const auto& step : result.plan) plan_text += step.toString() + "\n";
  if (result.solved()) plan_text += "; cost = " + costText(result.cost) + "\n";
  if (result.solved() && !options.out.empty()) writeFileAtomically(options.out, plan_text);

  if (options.json) {
    const nlohmann::json j = app::taskPlanJson(result);
    std::cout << j.dump(2) << "\n";
  } else if (result.solved()) {
    std::cout << plan_text;
  }

  switch (result.status) {
    case TaskPlanStatus::Solved: return kExitOk;
    case TaskPlanStatus::Unsolvable:
    case TaskPlanStatus::Timeout:
      if (!options.json)
        std::cerr << "refinery: " << toString(result.status) << ": " << result.message << "\n";
      return kExitNoSolution;
    case TaskPlanStatus::Error: break;
  }
  throw PluginError("planner '" + options.planner + "': " + result.message);
}

const RegisterCommand registration(30, [](CLI::App& root) {
  auto* app = root.add_subcommand("plan", "Solve a PDDL domain and problem with a task planner");
  auto options = std::make_shared<PlanOptions>();
  app->add_option("domain", options->domain, "PDDL domain file")->required();
  app->add_option("problem", options->problem, "PDDL problem file")->required();
  app->add_option("--planner", options->planner,
                  "task-planner plugin (default: the default config's, examples/defaults.yaml)");
  app->add_option("--out", options->out, "also write the plan to this file (atomically)");
  app->add_flag("--json", options->json, "print status, plan, cost and statistics as JSON");
  app->add_option("--time-limit", options->time_limit, "seconds (default: no limit)");
  app->add_option("--settings", options->settings,
                  "the planner's settings as a YAML map, as under plugins.task_planner in a run "
                  "config (e.g. '{ehc: false}')");
  return Command{app, [options] { return runPlan(*options); }};
});

}  // namespace
}  // namespace refinery::app
