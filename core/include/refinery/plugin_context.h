#pragma once
/// @file
/// What a plugin factory receives besides its own YAML settings.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace refinery {

class RobotModel;

struct PluginContext {
  /// Relative paths in the plugin's settings resolve against this folder (the config file's).
  std::filesystem::path config_dir = std::filesystem::current_path();
  /// The file the settings came from, for error messages ("" when built in code).
  std::string config_file;
  /// Where the settings sit in that file, e.g. "plugins.samplers.grasp_pose".
  std::string key_path;
  /// The robot of the run; null for plugins created without one (e.g. a task planner).
  std::shared_ptr<const RobotModel> robot;
  /// The run's seed; a plugin that needs its own randomness derives it from this.
  std::uint64_t seed = 0;
  /// The roles the run's domain gives plan steps and parameters (plan_steps.h), so that a
  /// sampler can refuse at once a feature that needs a role the domain lacks; unset when
  /// the plugin is created without a domain (e.g. in a unit test).
  std::optional<std::vector<std::string>> plan_roles;
};

}  // namespace refinery
