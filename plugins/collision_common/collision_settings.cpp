#include "collision_settings.h"

#include <algorithm>
#include <cmath>

#include "refinery/error.h"

namespace refinery::detail {

namespace {

std::string located(const PluginContext& context, const YAML::Node& node, const std::string& key) {
  std::string where = formatLocation(context.config_file.empty() ? "<config>" : context.config_file,
                                     node.Mark().line >= 0 ? node.Mark().line + 1 : 0,
                                     node.Mark().column >= 0 ? node.Mark().column + 1 : 0);
  std::string path = context.key_path;
  if (!key.empty()) path += path.empty() ? key : "." + key;
  return where + ": " + (path.empty() ? std::string() : path + ": ");
}

double readLength(const YAML::Node& node, const PluginContext& context, const std::string& key) {
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(located(context, node, key) + "expected a number, got '" +
                      (node.IsScalar() ? node.Scalar() : std::string("a non-scalar")) + "'");
  }
  if (!std::isfinite(value) || value < 0.0)
    throw ConfigError(located(context, node, key) + "must be a finite number >= 0, got " +
                      node.Scalar());
  return value;
}

}  // namespace

CollisionSettings parseCollisionSettings(const YAML::Node& config, const PluginContext& context,
                                         const std::string& plugin,
                                         const std::vector<std::string>& mesh_modes) {
  CollisionSettings settings;
  if (!config || config.IsNull()) return settings;
  if (!config.IsMap())
    throw ConfigError(located(context, config, "") + "the settings of collision plugin '" +
                      plugin + "' must be a mapping");
  static const char* const kKeys[] = {"padding", "penetration_tolerance", "mesh_as"};
  for (const auto& entry : config) {
    const std::string key = entry.first.as<std::string>();
    if (key == "padding") {
      settings.padding = readLength(entry.second, context, key);
    } else if (key == "penetration_tolerance") {
      settings.penetration_tolerance = readLength(entry.second, context, key);
    } else if (key == "mesh_as") {
      const std::string value = entry.second.IsScalar() ? entry.second.Scalar() : "";
      if (std::find(mesh_modes.begin(), mesh_modes.end(), value) == mesh_modes.end()) {
        std::string valid;
        for (const auto& m : mesh_modes) valid += (valid.empty() ? "" : ", ") + m;
        throw ConfigError(located(context, entry.second, key) + "unknown value '" + value +
                          "' for collision plugin '" + plugin + "' (valid: " + valid + ")");
      }
      settings.mesh_as = value == "mesh" ? MeshMode::Mesh : MeshMode::ConvexHull;
    } else {
      std::string valid;
      for (const char* k : kKeys) valid += (valid.empty() ? "" : ", ") + std::string(k);
      throw ConfigError(located(context, entry.first, key) + "unknown key '" + key +
                        "' for collision plugin '" + plugin + "' (valid keys: " + valid + ")");
    }
  }
  if (settings.mesh_as == MeshMode::Mesh && settings.padding > 0.0)
    throw ConfigError(located(context, config, "padding") +
                      "padding needs mesh_as: convex_hull (a triangle surface cannot be padded)");
  return settings;
}

}  // namespace refinery::detail
