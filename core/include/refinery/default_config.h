#pragma once
/// @file
/// The defaults of a run config, read from examples/defaults.yaml (built into the library):
/// the plugins a config that leaves them out gets. Core names no plugin in its code; this
/// file is the one place a user reads to see what the defaults are.

#include <string>

#include <yaml-cpp/yaml.h>

namespace refinery {

/// The built-in defaults, parsed once.
const YAML::Node& defaultConfig();
/// The default `{plugin: NAME, ...}` mapping for `key`: "domain", or one of the keys
/// under `plugins:` ("task_planner", "motion_planner", "collision_world").
YAML::Node defaultPluginSettings(const std::string& key);
/// Its plugin name.
std::string defaultPlugin(const std::string& key);
/// Where the defaults come from, for messages.
const char* defaultConfigName();

}  // namespace refinery
