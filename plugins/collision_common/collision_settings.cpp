#include "collision_settings.h"

#include "refinery/config.h"
#include "refinery/robot_model.h"

namespace refinery::detail {

CollisionSettings parseCollisionSettings(const YAML::Node& config, const PluginContext& context,
                                         const std::string& plugin,
                                         const std::vector<std::string>& mesh_modes,
                                         const std::function<void(ConfigReader&)>& more) {
  ConfigReader reader(config, context.config_file, context.key_path);
  reader.allow("plugin");
  CollisionSettings settings;
  settings.padding = reader.getPositive("padding", settings.padding, true);
  settings.self_padding = reader.getPositive("self_padding", settings.self_padding, true);
  settings.self_padding_groups =
      reader.get<std::vector<std::string>>("self_padding_groups", settings.self_padding_groups);
  for (const std::string& group : settings.self_padding_groups) {
    if (context.robot && context.robot->hasGroup(group)) continue;
    std::string known;
    if (context.robot)
      for (const JointGroup& g : context.robot->groups())
        known += (known.empty() ? "" : ", ") + g.name;
    reader.failAt("self_padding_groups",
                  "collision plugin '" + plugin + "': the robot has no group '" + group +
                      "' (its groups: " + (known.empty() ? "none" : known) + ")");
  }
  if (!settings.self_padding_groups.empty() && settings.self_padding <= 0.0)
    reader.failAt("self_padding_groups", "collision plugin '" + plugin +
                                             "': needs self_padding > 0 (the clearance to keep)");
  settings.penetration_tolerance =
      reader.getPositive("penetration_tolerance", settings.penetration_tolerance, true);
  const std::string mesh_as = reader.getChoice("mesh_as", "convex_hull", mesh_modes);
  settings.mesh_as = mesh_as == "mesh" ? MeshMode::Mesh : MeshMode::ConvexHull;
  settings.hull_max_vertices = static_cast<int>(reader.getInt("hull_max_vertices", 0, 0, 1000000));
  if (settings.hull_max_vertices > 0 && settings.hull_max_vertices < 8)
    reader.failAt("hull_max_vertices", "must be 0 (exact hulls) or at least 8");
  if (more) more(reader);
  reader.finish();
  if (settings.self_padding > 2.0 * settings.padding)
    reader.failAt("self_padding", "collision plugin '" + plugin +
                                      "': self_padding must be at most 2 x padding (it is "
                                      "measured with the padded shapes of both robot parts)");
  if (settings.mesh_as == MeshMode::Mesh && settings.padding > 0.0)
    reader.failAt("padding", "collision plugin '" + plugin +
                                 "': padding needs mesh_as: convex_hull (a triangle surface "
                                 "cannot be padded)");
  return settings;
}

}  // namespace refinery::detail
