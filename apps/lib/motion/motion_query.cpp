#include "motion_query.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "refinery/collision_world.h"
#include "refinery/config.h"
#include "refinery/deadline.h"
#include "refinery/error.h"
#include "refinery/moveit_yaml.h"
#include "refinery/path_length.h"
#include "refinery/robot_state.h"

namespace refinery::app {

namespace {

void readChoice(ConfigReader& root, const std::string& key, PluginChoice& choice) {
  if (!root.has(key)) {
    root.allow(key);
    return;
  }
  ConfigReader section = root.childReader(key);
  choice.plugin = section.require<std::string>("plugin");
  choice.settings = YAML::Clone(section.node());
  choice.config_file = root.file();
  choice.key_path = key;
}

std::shared_ptr<const Scene> loadAnyScene(const std::filesystem::path& file,
                                          const RobotModel& robot) {
  const YAML::Node root = loadYamlFile(file);
  if (isMoveItScene(root)) return readMoveItScene(root, file.string(), &robot).scene;
  return Scene::fromYaml(root, file);
}

/// Sets `values` (by variable name) in `state`; each must be a variable of `group`.
void setGroupJoints(RobotState& state, const JointGroup& group, const JointValues& values,
                    const std::string& where) {
  const RobotModel& robot = state.model();
  for (const auto& [name, value] : values) {
    const int v = robot.variableIndex(name);
    if (std::find(group.variables.begin(), group.variables.end(), v) == group.variables.end())
      throw ConfigError(where + ": joint '" + name + "' is not in group '" + group.name + "'");
    state.setPosition(v, value);
  }
}

/// A ConfigError naming the first of the group's variables outside its limits.
void checkLimits(const RobotModel& robot, const JointGroup& group, const Eigen::VectorXd& values,
                 const std::string& what) {
  for (std::size_t i = 0; i < group.variables.size(); ++i) {
    const int v = group.variables[i];
    const VariableLimits& limits = robot.variableLimits()[static_cast<std::size_t>(v)];
    const double x = values[static_cast<Eigen::Index>(i)];
    if (!limits.bounded) continue;
    if (x < limits.lower - 1e-9 || x > limits.upper + 1e-9) {
      std::ostringstream text;
      text << what << ": " << robot.variableNames()[static_cast<std::size_t>(v)] << " = " << x
           << " is outside its limits [" << limits.lower << ", " << limits.upper << "]";
      throw ConfigError(text.str());
    }
  }
}

YAML::Node settingsWithPlugin(const PluginChoice& choice) {
  YAML::Node settings = choice.settings.IsDefined() && !choice.settings.IsNull()
                            ? YAML::Clone(choice.settings)
                            : YAML::Node(YAML::NodeType::Map);
  settings["plugin"] = choice.plugin;
  return settings;
}

PluginContext contextFor(const PluginChoice& choice, const ResolvedQuery& resolved,
                         std::uint64_t seed) {
  PluginContext context;
  context.robot = resolved.robot;
  context.seed = seed;
  context.config_file = choice.config_file;
  context.key_path = choice.key_path;
  if (!choice.config_file.empty())
    context.config_dir = std::filesystem::path(choice.config_file).parent_path();
  return context;
}

}  // namespace

PluginPtr<CollisionWorld> makeQueryWorld(const PluginChoice& choice, const ResolvedQuery& resolved,
                                         std::uint64_t seed, PluginLoader& loader) {
  auto world = loader.create<CollisionWorld>(choice.plugin, settingsWithPlugin(choice),
                                             contextFor(choice, resolved, seed));
  world->setRobotState(resolved.start);
  populateCollisionWorld(SceneState(resolved.scene), *world);
  return world;
}

void checkGroupSize(const Eigen::VectorXd& values, const JointGroup& group,
                    const std::string& what) {
  if (values.size() != static_cast<Eigen::Index>(group.variables.size())) {
    throw ConfigError(what + ": " + std::to_string(values.size()) + " values for group '" +
                      group.name + "', which has " + std::to_string(group.variables.size()));
  }
}

std::vector<std::string> groupVariables(const ResolvedQuery& resolved) {
  std::vector<std::string> names;
  for (int v : resolved.robot->group(resolved.group).variables)
    names.push_back(resolved.robot->variableNames()[static_cast<std::size_t>(v)]);
  return names;
}

void readMotionConfig(const std::filesystem::path& file, PluginChoice& planner,
                      PluginChoice& collision) {
  ConfigReader root(loadYamlFile(file), file.string(), "");
  readChoice(root, "motion_planner", planner);
  readChoice(root, "collision_world", collision);
  root.finish();
}

ResolvedQuery resolveQuery(const MotionQuery& query, std::shared_ptr<const RobotModel> robot_model,
                           bool goal_required) {
  RobotLoadOptions options;
  options.srdf = query.srdf;
  std::shared_ptr<const RobotModel> model =
      robot_model ? std::move(robot_model) : RobotModel::load(query.robot, options);
  ResolvedQuery out{model, nullptr, "", RobotState(model), {}, query.time_limit};
  const RobotModel& robot = *out.robot;
  out.scene = query.scene.empty() ? SceneBuilder().build() : loadAnyScene(query.scene, robot);
  std::optional<MoveItRequest> request;
  if (!query.request.empty()) request = loadMoveItRequest(query.request, &robot);
  out.group = !query.group.empty() ? query.group : request ? request->group_name : "";
  if (out.group.empty())
    throw ConfigError("no group to plan: give --group, or a request with a group_name");
  if (!robot.hasGroup(out.group)) {
    std::string groups;
    for (const auto& g : robot.groups()) groups += (groups.empty() ? "" : ", ") + g.name;
    throw ConfigError(
        "robot '" + robot.name() + "' has no group '" + out.group + "' (groups: " + groups + ")" +
        (request && query.group.empty() ? "; map the request's group with --group" : ""));
  }
  const JointGroup& group = robot.group(out.group);

  out.scene->applyRobotInit(out.start);
  // The request's start state is the whole robot's (a Panda's fingers too); only the
  // group's values must lie within the limits.
  if (request) {
    for (const auto& [name, value] : request->start_joints) out.start.setPosition(name, value);
  }
  if (query.start) {
    checkGroupSize(*query.start, group, "--start");
    out.start.setGroupPositions(group, *query.start);
  }
  checkLimits(robot, group, out.start.groupPositions(group),
              query.start ? "--start"
              : request   ? query.request.string() + ": start_state: the start"
                          : "the start");

  RobotState goal = out.start;
  if (request) setGroupJoints(goal, group, request->goal_joints, request->goal_location);
  if (query.goal) {
    checkGroupSize(*query.goal, group, "--goal");
    goal.setGroupPositions(group, *query.goal);
  } else if (!request && goal_required) {
    throw ConfigError("no goal: give --goal or a request with joint goal constraints");
  }
  out.goal = goal.groupPositions(group);
  checkLimits(robot, group, out.goal,
              query.goal ? "--goal" : request->goal_location + ": goal_constraints: the goal");
  if (out.time_limit <= 0.0 && request) out.time_limit = request->allowed_planning_time;
  return out;
}

MotionValidation checkPathDensely(const std::vector<Eigen::VectorXd>& path, const RobotState& start,
                                  const JointGroup& group, CollisionWorld& world,
                                  double resolution) {
  MotionValidation out;
  RobotState state = start;
  auto check = [&](const Eigen::VectorXd& q, std::size_t segment) {
    state.setGroupPositions(group, q);
    world.setRobotState(state);
    ++out.states_checked;
    CollisionReport report;
    if (!world.inCollision(&report)) return true;
    std::ostringstream text;
    text << "segment " << segment << " collides";
    if (!report.contacts.empty())
      text << ": " << report.contacts[0].body_a << " ~ " << report.contacts[0].body_b;
    out.detail = text.str();
    return false;
  };
  if (path.empty()) {
    out.detail = "no path";
    return out;
  }
  if (!check(path[0], 0)) return out;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd delta = path[i] - path[i - 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / resolution)));
    for (int k = 1; k <= steps; ++k) {
      if (!check(path[i - 1] + delta * (static_cast<double>(k) / steps), i - 1)) return out;
    }
  }
  out.valid = true;
  out.detail = std::to_string(out.states_checked) + " states collision-free";
  return out;
}

MotionAnswer planQuery(const MotionQuery& query, const ResolvedQuery& resolved,
                       PluginLoader& loader) {
  MotionAnswer out;
  out.group = resolved.group;
  const JointGroup& group = resolved.robot->group(resolved.group);
  out.variables = groupVariables(resolved);
  auto world = makeQueryWorld(query.collision, resolved, query.seed, loader);
  auto planner =
      loader.create<MotionPlanner>(query.planner.plugin, settingsWithPlugin(query.planner),
                                   contextFor(query.planner, resolved, query.seed));
  MotionRequest request{resolved.group, resolved.start, resolved.goal};
  out.result = planner->plan(request, *world, Deadline::in(resolved.time_limit));
  if (!out.result.solved()) return out;
  // Core's measure of every trajectory: joint space, continuous joints the short way round,
  // metres of travel for a planar base.
  Trajectory piece;
  piece.group = resolved.group;
  piece.joint_names = out.variables;
  piece.waypoints = out.result.path;
  out.path_length = pathLength(piece, *resolved.robot).length;
  if (!query.validate_with.empty()) {
    PluginChoice second{query.validate_with, {}, "", "validate_with"};
    auto check_world = makeQueryWorld(second, resolved, query.seed, loader);
    out.validation = checkPathDensely(out.result.path, resolved.start, group, *check_world);
  }
  return out;
}

nlohmann::json MotionAnswer::json() const {
  nlohmann::json j = {{"status", toString(result.status)},
                      {"solved", result.solved()},
                      {"group", group},
                      {"variables", variables},
                      {"planning_time_s", result.planning_time_s},
                      {"simplify_time_s", result.simplify_time_s},
                      {"states_checked", result.states_checked},
                      {"path_length", path_length},
                      {"waypoints", result.path.size()},
                      {"message", result.message}};
  nlohmann::json path = nlohmann::json::array();
  for (const auto& q : result.path)
    path.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  j["path"] = path;
  if (validation) {
    j["validated"] = validation->valid;
    j["validation"] = {{"states_checked", validation->states_checked},
                       {"detail", validation->detail}};
  }
  return j;
}

Eigen::VectorXd parseJointValues(const std::string& text, const std::string& what) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<double> values;
  std::string word;
  while (in >> word) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size() || !std::isfinite(value))
      throw ConfigError(what + ": '" + word + "' is not a number");
    values.push_back(value);
  }
  if (values.empty()) throw ConfigError(what + ": no joint values");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace refinery::app
