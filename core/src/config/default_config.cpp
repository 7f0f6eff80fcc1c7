#include "refinery/default_config.h"

#include "refinery/error.h"

namespace refinery {

// The text of examples/defaults.yaml, generated into the build tree (core/CMakeLists.txt).
extern const char* const kDefaultConfigText;

const char* defaultConfigName() {
  return "defaults.yaml (built in)";
}

const YAML::Node& defaultConfig() {
  static const YAML::Node root = YAML::Load(kDefaultConfigText);
  return root;
}

YAML::Node defaultPluginSettings(const std::string& key) {
  const YAML::Node& root = defaultConfig();
  const YAML::Node node = key == "domain" ? root["domain"] : root["plugins"][key];
  if (!node.IsMap() || !node["plugin"])
    throw ConfigError(std::string(defaultConfigName()) + ": no default for '" + key + "'");
  return YAML::Clone(node);
}

std::string defaultPlugin(const std::string& key) {
  return defaultPluginSettings(key)["plugin"].as<std::string>();
}

}  // namespace refinery
