// `refinery motion --robot URDF [--srdf SRDF] [--scene FILE] [--request FILE] [--group G]
//  [--start Q] [--goal Q] [--config FILE] [--planner P] [--collision C] [--validate-with C]
//  [--seed N] [--time-limit S] [--json FILE] [--html FILE]`: one motion-planning query, outside a
//  TAMP run.
#include <iostream>
#include <memory>

#include "command.h"
#include "motion/motion_query.h"
#include "motion/motion_replay.h"
#include "motion_options.h"
#include "refinery/atomic_file.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {
namespace {

struct MotionOptions {
  MotionOptionsCommon common;
  std::string scene, request;
  std::string start, goal;
  std::string json;
  std::string html;
};

int runMotion(const MotionOptions& options) {
  MotionQuery query = options.common.query();
  query.scene = options.scene;
  query.request = options.request;
  if (!options.start.empty()) query.start = parseJointValues(options.start, "--start");
  if (!options.goal.empty()) query.goal = parseJointValues(options.goal, "--goal");
  const ResolvedQuery resolved = resolveQuery(query);
  PluginLoader::Options loader_options;
  loader_options.paths = options.common.pluginPaths();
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
              << " (joint space; metres of travel for a planar base)\n";
  }
  if (answer.validation) {
    std::cout << "validated with " << query.validate_with << ": "
              << (answer.validation->valid ? "yes" : "no") << " (" << answer.validation->detail
              << ")\n";
  }
  if (!options.json.empty()) writeFileAtomically(options.json, answer.json().dump(2) + "\n");
  if (!options.html.empty())
    writeFileAtomically(options.html, renderMotionReplay(query, resolved, answer));
  if (answer.validation && !answer.validation->valid) return kExitNoSolution;
  return r.solved() ? kExitOk : kExitNoSolution;
}

const RegisterCommand registration(45, [](CLI::App& root) {
  auto options = std::make_shared<MotionOptions>();
  auto* app = root.add_subcommand(
      "motion",
      "Plan one motion of one joint group in a scene (Refinery's or a MoveIt PlanningScene), "
      "from a MoveIt MotionPlanRequest or a start and goal given here");
  options->common.addOptions(*app);
  app->add_option("--scene", options->scene,
                  "Scene: Refinery's scene file or a MoveIt PlanningScene YAML (default: empty)")
      ->check(CLI::ExistingFile);
  app->add_option("--request", options->request,
                  "MoveIt MotionPlanRequest YAML: group_name, start_state, joint goal")
      ->check(CLI::ExistingFile);
  app->add_option("--start", options->start,
                  "Start values of the group's variables, \"a,b,c,...\" (default: the request's "
                  "start, else the scene's robot state)");
  app->add_option("--goal", options->goal,
                  "Goal values of the group's variables, \"a,b,c,...\" (default: the request's)");
  app->add_option("--json", options->json, "Write the result and path as JSON (atomically)");
  app->add_option("--html", options->html,
                  "Write a 3-D replay of the path as one self-contained HTML page into this file "
                  "(atomically; docs/viewer.md)");
  return Command{app, [options] { return runMotion(*options); }};
});

}  // namespace
}  // namespace refinery::app
