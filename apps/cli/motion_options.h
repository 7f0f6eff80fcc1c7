#pragma once
// The options `refinery motion` and `refinery bench motion` share: the robot, the group,
// the plugins (flags or a config), the second plugin that re-checks, the seed, the time
// limit and extra plugin folders; query() turns them into a MotionQuery.
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "motion/motion_query.h"

namespace refinery::app {

struct MotionOptionsCommon {
  MotionQuery base;
  std::string config;
  std::string planner, collision;
  std::vector<std::string> plugin_paths;

  /// Adds --robot, --srdf, --group, --config, --planner, --collision, --validate-with
  /// (default `validate_default`), --plugin-path, --seed and --time-limit.
  void addOptions(CLI::App& app, const std::string& validate_default = "");
  /// The query the options give (reads --config; a flag's plugin replaces the config's,
  /// and the config's settings stay only for the plugin it names).
  MotionQuery query() const;
  std::vector<std::filesystem::path> pluginPaths() const;
};

}  // namespace refinery::app
