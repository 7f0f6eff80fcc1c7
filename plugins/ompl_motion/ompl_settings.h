#pragma once
// The settings of the "ompl" motion planner, read strictly from its YAML mapping. The keys
// and their defaults are documented at the factory (ompl_plugin.cpp) and in
// docs/motion-planning.md.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/plugin_context.h"

namespace refinery::detail {

struct OmplSettings {
  std::string planner = "RRTConnect";
  /// OMPL planner parameters by name (ompl::base::ParamSet), e.g. {range: 0.5}.
  std::map<std::string, std::string> planner_params;
  double time_limit = 1.0;  ///< seconds per plan() call
  /// Collision checks at most per search; 0: no limit. Unlike time_limit, a search cut by
  /// this budget ends at the same point on any machine, so the run stays reproducible.
  std::size_t max_checks = 0;
  /// Longest step between checked states of the final path (and of a direct motion): a
  /// Euclidean length over the group's variables (GroupSpace::stepDistance).
  double resolution = 0.02;
  /// For a planar base group, `resolution` in its place (unset: `resolution`). A base's
  /// step is mostly metres of travel, and a padding only keeps a path clear of what the
  /// checks between its states could miss while no point of the robot moves more than
  /// about twice the padding in one step: 0.008 with a 4 mm padding.
  std::optional<double> base_resolution;
  /// Longest step while searching and shortening; the path found is then re-checked at
  /// `resolution` (if it fails: shortened again at `resolution`, then the planner's own
  /// path, then a search at `resolution`). Below `resolution` it counts as `resolution`.
  double search_resolution = 0.1;
  bool direct_first = true;  ///< try the straight motion before searching
  bool simplify = true;
  /// For a planar base: try drive-and-turn connections directly (with direct_first) and
  /// shortcut with them after simplifying (base_shortcut.h).
  bool base_shortcuts = true;
  bool smooth = false;  ///< B-spline smoothing after shortcutting
  /// Seconds, at most, spent simplifying; 0: no limit of its own (only the call's Deadline).
  /// Simplification is bounded work anyway; a time limit that bites makes the path depend on
  /// the machine's speed, so the same seed would no longer give the same run.
  double simplify_time = 0.0;
  bool interpolate = false;
  int max_waypoints = 100;
  std::optional<std::vector<double>> base_bounds;  ///< xmin, xmax, ymin, ymax
  double base_margin = 1.0;  ///< metres around start and goal when there are no bounds
  std::uint64_t seed = 0;
  std::string log_level = "warn";
};

/// Reads the settings; ConfigError (file:line:col, key path) for anything it cannot accept.
/// Planner parameters are checked against the planner's ParamSet when it is first built.
OmplSettings parseOmplSettings(const YAML::Node& config, const PluginContext& context);

}  // namespace refinery::detail
