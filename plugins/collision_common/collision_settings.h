#pragma once
// The YAML settings both collision plugins accept, validated strictly (unknown key ->
// ConfigError listing the valid keys, naming file:line and the key path).
//
//   padding: 0.0                 # metres added around every ROBOT LINK shape and every
//                                # object while ATTACHED to a link (>= 0); free objects
//                                # are never padded
//   self_padding: 0.0            # clearance kept between two parts of the robot (links
//                                # and held objects), from 0 to 2 x padding: padding
//                                # guards against the world, and a robot whose tucked
//                                # arms sit millimetres apart must not collide with itself
//   self_padding_groups: []      # the SRDF groups between which self_padding applies (e.g.
//                                # [left_arm, right_arm]: the arms and what they hold keep
//                                # it from each other, other robot pairs are judged bare);
//                                # empty: between every two robot parts
//   penetration_tolerance: 1e-5  # contacts shallower than this (metres) do not count, so
//                                # objects resting on a surface are not "in collision"
//   mesh_as: convex_hull         # how meshes collide; "convex_hull" (both plugins) or
//                                # "mesh" (FCL only: the triangle surface, BVHModel<OBBRSS>)
//   hull_max_vertices: 0         # 0: exact hulls; else hulls with more vertices are
//                                # simplified to about this many (>= 8), faster to collide

#include <functional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/config.h"
#include "refinery/plugin_context.h"

namespace refinery::detail {

enum class MeshMode { ConvexHull, Mesh };

struct CollisionSettings {
  double padding = 0.0;
  double self_padding = 0.0;
  std::vector<std::string> self_padding_groups;  ///< empty: every pair (self_clearance_scope.h)
  double penetration_tolerance = 1e-5;
  MeshMode mesh_as = MeshMode::ConvexHull;
  int hull_max_vertices = 0;  ///< 0: exact hulls
};

/// `plugin` names the plugin in messages; `mesh_modes` lists the mesh_as values it supports;
/// `more` reads the plugin's own keys from the same mapping (before unknown keys are
/// refused).
CollisionSettings parseCollisionSettings(const YAML::Node& config, const PluginContext& context,
                                         const std::string& plugin,
                                         const std::vector<std::string>& mesh_modes,
                                         const std::function<void(ConfigReader&)>& more = {});

}  // namespace refinery::detail
