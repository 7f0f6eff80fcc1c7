// `refinery motion --robot URDF [--srdf SRDF] [--scene FILE] [--request FILE] [--group G]
//  [--start Q] [--goal Q] [--config FILE] [--planner P] [--collision C] [--validate-with C]
//  [--seed N] [--time-limit S] [--json FILE]`: one motion-planning query, outside a TAMP run.
#include <iostream>
#include <memory>

#include "command.h"
#include "motion/motion_query.h"
#include "refinery/atomic_file.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {
namespace {

struct MotionOptions {
  MotionQuery query;
  std::string start, goal;
  std::string config;
  std::string planner, collision;
  std::vector<std::string> plugin_paths;
  std::string json;
};

int runMotion(MotionOptions& options) {
  MotionQuery& query = options.query;
  if (!options.config.empty()) readMotionConfig(options.config, query.planner, query.collision);
  // A flag names the plugin; its settings come along only from a config naming the same one.
  auto choose = [](PluginChoice& choice, const std::string& plugin) {
    if (plugin.empty() || plugin == choice.plugin) return;
    choice.plugin = plugin;
    choice.settings = YAML::Node();
    choice.config_file.clear();
  };
  choose(query.planner, options.planner);
  choose(query.collision, options.collision);
  if (!options.start.empty()) query.start = parseJointValues(options.start, "--start");
  if (!options.goal.empty()) query.goal = parseJointValues(options.goal, "--goal");
  const ResolvedQuery resolved = resolveQuery(query);
  PluginLoader::Options loader_options;
  for (const auto& p : options.plugin_paths) loader_options.paths.emplace_back(p);
  PluginLoader loader(loader_options);
  const MotionAnswer answer = planQuery(query, resolved, loader);
  const MotionPlanResult& r = answer.result;
  std::cout << "status: " << toString(r.status) << (r.message.empty() ? "" : " (" + r.message + ")")
            << "\n"
            << "group: " << answer.group << " (" << answer.variables.size() << " variables), "
            << query.planner.plugin << " in " << query.collision.plugin << "\n"
            << "planning time: " << r.planning_time_s << " s, states checked: " << r.states_checked
            << "\n";
  if (r.solved()) {
    std::cout << "path: " << r.path.size() << " waypoints, length " << answer.path_length
              << " (joint space)\n";
  }
  if (answer.validation) {
    std::cout << "validated with " << query.validate_with << ": "
              << (answer.validation->valid ? "yes" : "no") << " (" << answer.validation->detail
              << ")\n";
  }
  if (!options.json.empty()) writeFileAtomically(options.json, answer.json().dump(2) + "\n");
  if (answer.validation && !answer.validation->valid) return kExitNoSolution;
  return r.solved() ? kExitOk : kExitNoSolution;
}

const RegisterCommand registration(45, [](CLI::App& root) {
  auto options = std::make_shared<MotionOptions>();
  auto* app = root.add_subcommand(
      "motion",
      "Plan one motion of one joint group in a scene (Refinery's or a MoveIt PlanningScene), "
      "from a MoveIt MotionPlanRequest or a start and goal given here");
  MotionQuery& q = options->query;
  app->add_option("--robot", q.robot, "Robot URDF")->required()->check(CLI::ExistingFile);
  app->add_option("--srdf", q.srdf, "Its SRDF (default: <urdf stem>.srdf beside it)")
      ->check(CLI::ExistingFile);
  app->add_option("--scene", q.scene,
                  "Scene: Refinery's scene file or a MoveIt PlanningScene YAML (default: empty)")
      ->check(CLI::ExistingFile);
  app->add_option("--request", q.request,
                  "MoveIt MotionPlanRequest YAML: group_name, start_state, joint goal")
      ->check(CLI::ExistingFile);
  app->add_option("--group", q.group,
                  "SRDF group to plan (overrides the request's group_name, e.g. panda_arm -> arm)");
  app->add_option("--start", options->start,
                  "Start values of the group's variables, \"a,b,c,...\" (default: the request's "
                  "start, else the scene's robot state)");
  app->add_option("--goal", options->goal,
                  "Goal values of the group's variables, \"a,b,c,...\" (default: the request's)");
  app->add_option("--config", options->config,
                  "YAML with motion_planner: and collision_world: (plugin and settings, as in a "
                  "run config's plugins:)")
      ->check(CLI::ExistingFile);
  app->add_option("--planner", options->planner, "Motion-planner plugin (default: ompl)");
  app->add_option("--collision", options->collision, "Collision-world plugin (default: bullet)");
  app->add_option("--validate-with", q.validate_with,
                  "Re-check the path densely in this collision plugin (e.g. fcl)");
  app->add_option("--plugin-path", options->plugin_paths, "Extra folders to load plugins from");
  app->add_option("--seed", q.seed, "Seed of the planner (default 1)");
  app->add_option("--time-limit", q.time_limit,
                  "Seconds for the planner (default: the request's allowed_planning_time, and "
                  "the planner's own limit)")
      ->check(CLI::NonNegativeNumber);
  app->add_option("--json", options->json, "Write the result and path as JSON (atomically)");
  return Command{app, [options] { return runMotion(*options); }};
});

}  // namespace
}  // namespace refinery::app
