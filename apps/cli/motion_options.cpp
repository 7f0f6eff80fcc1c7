#include "motion_options.h"

namespace refinery::app {

void MotionOptionsCommon::addOptions(CLI::App& app, const std::string& validate_default) {
  app.add_option("--robot", base.robot, "Robot URDF")->required()->check(CLI::ExistingFile);
  app.add_option("--srdf", base.srdf, "Its SRDF (default: <urdf stem>.srdf beside it)")
      ->check(CLI::ExistingFile);
  app.add_option("--group", base.group,
                 "SRDF group to plan (overrides a request's group_name, e.g. panda_arm -> arm)");
  app.add_option("--config", config,
                 "YAML with motion_planner: and collision_world: (plugin and settings, as in a "
                 "run config's plugins:)")
      ->check(CLI::ExistingFile);
  app.add_option("--planner", planner, "Motion-planner plugin (default: ompl)");
  app.add_option("--collision", collision, "Collision-world plugin (default: bullet)");
  base.validate_with = validate_default;
  app.add_option(
      "--validate-with", base.validate_with,
      "Re-check each path densely in this collision plugin (e.g. fcl; \"\": no)" +
          (validate_default.empty() ? std::string() : " (default " + validate_default + ")"));
  app.add_option("--plugin-path", plugin_paths, "Extra folders to load plugins from");
  app.add_option("--seed", base.seed, "Seed of the planner (default 1)");
  app.add_option("--time-limit", base.time_limit,
                 "Seconds for the planner per query (default: the request's "
                 "allowed_planning_time, and the planner's own limit)")
      ->check(CLI::NonNegativeNumber);
}

MotionQuery MotionOptionsCommon::query() const {
  MotionQuery q = base;
  if (!config.empty()) readMotionConfig(config, q.planner, q.collision);
  auto choose = [](PluginChoice& choice, const std::string& plugin) {
    if (plugin.empty() || plugin == choice.plugin) return;
    choice.plugin = plugin;
    choice.settings = YAML::Node();
    choice.config_file.clear();
  };
  choose(q.planner, planner);
  choose(q.collision, collision);
  return q;
}

std::vector<std::filesystem::path> MotionOptionsCommon::pluginPaths() const {
  return {plugin_paths.begin(), plugin_paths.end()};
}

}  // namespace refinery::app
