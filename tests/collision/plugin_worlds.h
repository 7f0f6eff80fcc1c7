#pragma once
// Collision worlds made through the PluginLoader, as a run makes them, for the tests and
// benchmarks of tests/collision.

#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "refinery/collision_world.h"
#include "refinery/plugin_context.h"
#include "refinery/plugin_loader.h"
#include "refinery/sdk/testing/collision_world_conformance.h"

namespace refinery::test {

/// A world of plugin `plugin` ("bullet", "fcl") with settings `yaml` (a mapping).
inline std::shared_ptr<CollisionWorld> makePluginWorld(const std::string& plugin,
                                                       std::shared_ptr<const RobotModel> robot,
                                                       const std::string& yaml = "{}") {
  PluginLoader loader;
  PluginContext context;
  context.robot = std::move(robot);
  context.key_path = "plugins.collision_world";
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = plugin;
  return std::shared_ptr<CollisionWorld>(loader.create<CollisionWorld>(plugin, config, context));
}

inline refinery::testing::CollisionWorldFactoryParam pluginParam(const std::string& plugin,
                                                                 const std::string& yaml = "{}",
                                                                 const std::string& label = "") {
  return {label.empty() ? plugin : label, [plugin, yaml](std::shared_ptr<const RobotModel> robot) {
            return makePluginWorld(plugin, std::move(robot), yaml);
          }};
}

}  // namespace refinery::test
