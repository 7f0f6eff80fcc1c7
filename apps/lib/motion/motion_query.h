#pragma once
// One motion-planning query outside a TAMP run (`refinery motion`, and the bench of
// MotionBenchMaker-style problem folders): a robot, a scene (Refinery's scene file or a
// MoveIt PlanningScene), a start and a joint goal for one group (from a MoveIt
// MotionPlanRequest, the command line, or both), planned by a motion-planner plugin in a
// collision-world plugin, and the path re-checked densely in a second collision plugin
// when asked.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "refinery/motion_planner.h"
#include "refinery/plugin_loader.h"
#include "refinery/robot_model.h"
#include "refinery/scene.h"

namespace refinery::app {

/// A plugin and its settings (a YAML mapping; null for the plugin's defaults).
struct PluginChoice {
  std::string plugin;
  YAML::Node settings;
  std::string config_file;  ///< where the settings came from, for errors ("" for none)
  std::string key_path;     ///< e.g. "motion_planner"
};

/// Reads a motion config: `motion_planner:` and `collision_world:`, each a mapping with
/// `plugin:` and that plugin's settings (as a run config's `plugins:` has them). Either may
/// be absent (the defaults stay).
void readMotionConfig(const std::filesystem::path& file, PluginChoice& planner,
                      PluginChoice& collision);

struct MotionQuery {
  std::filesystem::path robot;    ///< URDF
  std::filesystem::path srdf;     ///< "": beside the URDF
  std::filesystem::path scene;    ///< Refinery scene or MoveIt PlanningScene; "": empty world
  std::filesystem::path request;  ///< MoveIt MotionPlanRequest; "": none
  /// The SRDF group to plan; overrides the request's group_name (MoveIt's Panda calls its
  /// arm panda_arm). Required without a request.
  std::string group;
  std::optional<Eigen::VectorXd> start;  ///< group values; overrides the request's start
  std::optional<Eigen::VectorXd> goal;   ///< group values; overrides the request's goal
  PluginChoice planner{"ompl", {}, "", "motion_planner"};
  PluginChoice collision{"bullet", {}, "", "collision_world"};
  std::string validate_with;  ///< re-check the path densely in this collision plugin ("": no)
  std::uint64_t seed = 1;
  double time_limit = 0.0;  ///< seconds for the planner; 0: the request's, or none
};

/// A query with its robot, world and endpoints resolved (what `plan` runs).
struct ResolvedQuery {
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const Scene> scene;
  std::string group;
  RobotState start;
  Eigen::VectorXd goal;
  double time_limit = 0.0;
};

/// Loads and checks everything a query names. Throws ConfigError/ModelError (bad input:
/// exit 2) naming the file and key: an unknown group, a start or goal of the wrong size or
/// outside the joint limits, a joint of the request the group lacks. `robot`, when given,
/// is the query's robot already loaded (a bench loads it once for all its problems).
/// Without `goal_required` (a collision checker), a query with no goal gets the start as
/// its goal.
ResolvedQuery resolveQuery(const MotionQuery& query,
                           std::shared_ptr<const RobotModel> robot = nullptr,
                           bool goal_required = true);

struct MotionValidation {
  bool valid = false;
  std::size_t states_checked = 0;
  std::string detail;  ///< "N states collision-free" or the first colliding state
};

struct MotionAnswer {
  std::string group;
  std::vector<std::string> variables;  ///< the group's, in the path's order
  MotionPlanResult result;
  /// The path's length as core measures trajectories (path_length.h): joint space, metres
  /// for a planar base (0 when unsolved).
  double path_length = 0.0;
  std::optional<MotionValidation> validation;
  nlohmann::json json() const;
};

/// Plans a resolved query with the query's plugins (made by `loader`).
MotionAnswer planQuery(const MotionQuery& query, const ResolvedQuery& resolved,
                       PluginLoader& loader);

/// A world of plugin `choice` (made by `loader`) holding the query's scene, its robot at the
/// query's start.
PluginPtr<CollisionWorld> makeQueryWorld(const PluginChoice& choice, const ResolvedQuery& resolved,
                                         std::uint64_t seed, PluginLoader& loader);
/// A ConfigError "what: N values for group 'G', which has M" unless `values` fits `group`.
void checkGroupSize(const Eigen::VectorXd& values, const JointGroup& group,
                    const std::string& what);
/// The names of the query group's variables, in the group's order.
std::vector<std::string> groupVariables(const ResolvedQuery& resolved);

/// Re-checks a path by interpolating each segment in steps of at most `resolution`
/// (radians or metres per variable) in `world`, which holds the scene.
MotionValidation checkPathDensely(const std::vector<Eigen::VectorXd>& path, const RobotState& start,
                                  const JointGroup& group, CollisionWorld& world,
                                  double resolution = 0.01);

/// "v1,v2,..." or "v1 v2 ..." as numbers; a ConfigError naming `what` otherwise.
Eigen::VectorXd parseJointValues(const std::string& text, const std::string& what);

}  // namespace refinery::app
