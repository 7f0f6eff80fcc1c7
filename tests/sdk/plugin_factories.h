#pragma once
// Plugins of the build tree made through the PluginLoader, as a run makes them, for the
// SDK conformance suites (only the build's plugin folder is searched).

#include <memory>
#include <string>

#include <yaml-cpp/yaml.h>

#include "plugin_support.h"
#include "refinery/plugin_loader.h"

namespace refinery::test {

template <class Interface>
std::shared_ptr<Interface> makeBuiltPlugin(const std::string& plugin, const std::string& key_path,
                                           const std::string& yaml = "{}",
                                           std::shared_ptr<const RobotModel> robot = nullptr) {
  PluginLoader loader(test::buildTreePlugins());
  PluginContext context;
  context.config_file = "conformance.yaml";
  context.key_path = key_path;
  context.robot = std::move(robot);
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = plugin;
  return std::shared_ptr<Interface>(loader.create<Interface>(plugin, config, context));
}

}  // namespace refinery::test
