#include "refinery/pick_place/session.h"

#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/learning/weights_file.h"
#include "refinery/pddl/task.h"
#include "refinery/pick_place/scenarios.h"
#include "refinery/pick_place/symbols.h"
#include "world_sync.h"

namespace refinery {

namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string() + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node pluginSettings(const std::optional<PluginSpec>& spec, const std::string& fallback) {
  if (spec) return spec->settings;
  YAML::Node node(YAML::NodeType::Map);
  node["plugin"] = fallback;
  return node;
}

}  // namespace

GeometricState initialState(const PickPlaceProblem& problem,
                            const std::shared_ptr<const RobotModel>& robot) {
  RobotState state(robot);
  problem.scene->applyRobotInit(state);
  return GeometricState{state, SceneState(problem.scene)};
}

PickPlaceSession::PickPlaceSession(const RunConfig& config, PluginLoader& loader)
    : config_(config), loader_(loader) {
  if (config_.robot.empty())
    throw ConfigError(config_.file.string() + ": missing required key 'robot'");
  if (config_.domain.empty())
    throw ConfigError(config_.file.string() + ": missing required key 'domain'");
  robot_ = RobotModel::load(config_.robot);
  domain_text_ = readFile(config_.domain);
  arms_ = findArms(*robot_);

  auto context = [&](const std::string& key_path) {
    PluginContext ctx;
    ctx.config_dir = config_.dir;
    ctx.config_file = config_.file.string();
    ctx.key_path = key_path;
    ctx.robot = robot_;
    ctx.seed = config_.seed;
    return ctx;
  };
  task_planner_ = loader_.create<TaskPlanner>(
      config_.task_planner ? config_.task_planner->plugin : "ff",
      pluginSettings(config_.task_planner, "ff"), context("plugins.task_planner"));
  // Created here once so that a bad setting fails early; run() makes one per run, seeded
  // with the run's seed, so that --seed changes the planner's random draws too.
  motion_planner_ = makeMotionPlanner(config_.seed);
  // One sampler per configured entry; a type without its own entry is served by the entry
  // of its family ("grasp_pose" serves grasp_pose_left and grasp_pose_right).
  std::map<std::string, ParameterSampler*>& by_key = samplers_by_key_;
  for (const auto& [key, spec] : config_.samplers) {
    samplers_.push_back(
        loader_.create<ParameterSampler>(spec.plugin, spec.settings, context(spec.key_path)));
    by_key[key] = samplers_.back().get();
  }
  std::vector<std::string> types{"base_pose"};
  for (const auto& arm : arms_) {
    types.push_back("grasp_pose_" + arm.name);
    types.push_back("putdown_pose_" + arm.name);
  }
  // A sampler for a type no parameter has (a typo such as grasp_poses) would be ignored
  // silently and the type it was meant for served by nothing.
  std::set<std::string> known{"grasp_pose", "putdown_pose"};
  known.insert(types.begin(), types.end());
  for (const auto& [key, spec] : config_.samplers) {
    if (known.count(key) != 0) continue;
    std::string valid;
    for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + k;
    throw ConfigError(nodeLocation(config_.file.string(), spec.settings) + ": " + spec.key_path +
                      ": no parameter has type '" + key + "' (valid: " + valid + ")");
  }
  for (const auto& type : types) {
    auto it = by_key.find(type);
    if (it == by_key.end()) {
      const auto family = type.substr(0, type.rfind('_'));
      it = by_key.find(family);
    }
    if (it != by_key.end()) samplers_by_type_[type] = it->second;
  }
  if (!config_.weights.empty()) {
    loadWeights(WeightsFile::read(config_.weights), config_.weights.string(), samplers_by_key_);
  }

  IkOptions options;
  options.max_attempts = 6;  // feasibility checks: a few restarts, most fail fast
  options.position_tolerance = 1e-3;
  options.orientation_tolerance = 1e-2;
  for (const auto& arm : arms_) {
    IkOptions arm_options = options;
    arm_options.tip_link = arm.tip_link;
    ik_.emplace(arm.group, IkSolver(robot_, arm.group, arm_options));
  }
}

PickPlaceSession::~PickPlaceSession() = default;

PluginPtr<MotionPlanner> PickPlaceSession::makeMotionPlanner(std::uint64_t seed) const {
  PluginContext ctx;
  ctx.config_dir = config_.dir;
  ctx.config_file = config_.file.string();
  ctx.key_path = "plugins.motion_planner";
  ctx.robot = robot_;
  ctx.seed = seed;
  return loader_.create<MotionPlanner>(
      config_.motion_planner ? config_.motion_planner->plugin : "ompl",
      pluginSettings(config_.motion_planner, "ompl"), ctx);
}

PickPlaceProblem PickPlaceSession::problem(std::uint64_t seed) const {
  if (!config_.problem.settings.IsDefined() || config_.problem.settings.IsNull()) {
    throw ConfigError(config_.file.string() + ": missing required key 'problem'");
  }
  return problemFromConfig(config_.problem.settings, config_.file.string(), config_.dir.string(),
                           seed);
}

PluginPtr<CollisionWorld> PickPlaceSession::makeWorld(const std::string& plugin,
                                                      const YAML::Node& settings) const {
  PluginContext ctx;
  ctx.config_dir = config_.dir;
  ctx.config_file = config_.file.string();
  ctx.key_path = "plugins.collision_world";
  ctx.robot = robot_;
  ctx.seed = config_.seed;
  return loader_.create<CollisionWorld>(plugin, settings, ctx);
}

RunOutcome PickPlaceSession::run(const PickPlaceProblem& problem, std::uint64_t seed,
                                 Deadline deadline, RefinementObserver* observer) {
  return run(problem, seed, deadline, observer, SessionRunOptions{});
}

PickPlaceResources PickPlaceSession::resourcesFor(CollisionWorld& world, MotionPlanner& planner,
                                                  Deadline deadline) {
  PickPlaceResources resources;
  resources.robot = robot_;
  resources.arms = arms_;
  resources.world = &world;
  resources.motion_planner = &planner;
  resources.samplers = samplers_by_type_;
  resources.deadline = deadline;
  resources.ik = [this, deadline](const RobotState& state, const ArmInfo& arm, const Pose& target,
                                  Rng& ik_rng) -> std::optional<Eigen::VectorXd> {
    const IkResult result = ik_.at(arm.group).solve(target, state.positions(), ik_rng, deadline);
    if (!result.solved()) return std::nullopt;
    RobotState solved = state;
    solved.setPositions(result.positions);
    return solved.groupPositions(state.model().group(arm.group));
  };
  return resources;
}

BoundPlan PickPlaceSession::bindFirstPlan(const PickPlaceProblem& problem, std::uint64_t seed,
                                          Deadline deadline) {
  BoundPlan bound;
  bound.initial = std::make_unique<GeometricState>(initialState(problem, robot_));
  const std::string problem_text = pickPlaceProblemPddl(problem, arms_, {});
  const pddl::Task task =
      pddl::Task::fromStrings(domain_text_, problem_text, config_.domain.string(),
                              "generated problem (" + problem.description + ")");
  const TaskPlanResult plan = task_planner_->plan(task, deadline);
  if (!plan.solved()) {
    throw Error("no symbolic plan for " + problem.description + ": " + toString(plan.status) + " " +
                plan.message);
  }
  bound.plan = plan.plan;
  bound.world = makeWorld(config_.collision_world ? config_.collision_world->plugin : "bullet",
                          pluginSettings(config_.collision_world, "bullet"));
  populateCollisionWorld(bound.initial->scene, *bound.world);
  bound.motion_planner = makeMotionPlanner(seed);
  PickPlaceResources resources = resourcesFor(*bound.world, *bound.motion_planner, deadline);
  resources.rng = Rng(seed).fork("ik");
  bound.refinement =
      std::make_unique<PickPlaceRefinement>(problem, bound.plan, *bound.initial, resources);
  return bound;
}

RunOutcome PickPlaceSession::run(const PickPlaceProblem& problem, std::uint64_t seed,
                                 Deadline deadline, RefinementObserver* observer,
                                 const SessionRunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  deadline = deadline.capped(config_.refinement.time_limit_s);
  RunOutcome outcome;
  outcome.scene = problem.scene;
  const GeometricState initial = initialState(problem, robot_);
  outcome.initial_state = std::make_unique<GeometricState>(initial);
  Rng rng(seed);

  PluginPtr<CollisionWorld> world =
      makeWorld(config_.collision_world ? config_.collision_world->plugin : "bullet",
                pluginSettings(config_.collision_world, "bullet"));
  populateCollisionWorld(initial.scene, *world);

  const PluginPtr<MotionPlanner> motion_planner = makeMotionPlanner(seed);
  PickPlaceResources resources = resourcesFor(*world, *motion_planner, deadline);

  auto finish = [&](const std::string& status, std::string message) {
    outcome.status = status;
    outcome.message = std::move(message);
    outcome.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(outcome);
  };

  {
    // A robot that starts in collision cannot make any first motion: refinement would
    // resample until its limits. Said at once, with the pairs, it is a clear status.
    const std::unique_ptr<CollisionWorld> probe = world->clone();
    std::map<std::string, std::string> attached;
    detail::syncWorld(*probe, attached, initial, arms_);
    CollisionReport report;
    if (probe->inCollision(&report)) {
      std::string pairs;
      for (const Contact& c : report.contacts)
        pairs += (pairs.empty() ? "" : ", ") + c.body_a + " <-> " + c.body_b;
      return finish("start_in_collision",
                    "the robot is in collision at its start state: " +
                        (pairs.empty() ? std::string("no pair reported") : pairs));
    }
  }

  const bool training = options.training_resamples > 0;
  const int max_replans = training ? 0 : config_.refinement.max_replans;
  for (int attempt = 0; attempt <= max_replans; ++attempt) {
    if (deadline.expired()) return finish("timeout", "the time limit passed");
    const std::string problem_text = pickPlaceProblemPddl(problem, arms_, outcome.facts);
    const pddl::Task task =
        pddl::Task::fromStrings(domain_text_, problem_text, config_.domain.string(),
                                "generated problem (" + problem.description + ")");
    const TaskPlanResult plan = task_planner_->plan(task, deadline);
    ++outcome.task_plans;
    if (!plan.solved()) {
      if (plan.status == TaskPlanStatus::Timeout)
        return finish("timeout", "task planning ran out of time");
      return finish("task_planning_failed",
                    std::string("no symbolic plan: ") + toString(plan.status) + " " + plan.message);
    }
    outcome.plan = plan.plan;

    resources.rng = rng.fork("ik").fork(static_cast<std::uint64_t>(attempt));
    PickPlaceRefinement refinement(problem, plan.plan, initial, resources);
    refinement.setObserver(observer);
    Rng refine_rng = rng.fork("refine").fork(static_cast<std::uint64_t>(attempt));
    RefinementResult result;
    if (training) {
      RandomizedRefinementSettings settings;
      settings.continue_after_success = true;
      settings.max_resamples = options.training_resamples;
      // Every iteration but the last ends in a resample: L + 1 iterations spend the budget.
      settings.max_iterations = options.training_resamples + 1;
      result = refineRandomized(refinement, settings, refine_rng, deadline);
    } else if (config_.refinement.algorithm == "backtracking") {
      BacktrackingSettings settings;
      settings.max_iterations = static_cast<std::size_t>(config_.refinement.max_iterations);
      result = refineBacktracking(refinement, settings, deadline);
    } else {
      RandomizedRefinementSettings settings;
      settings.max_iterations = static_cast<std::size_t>(config_.refinement.max_iterations);
      result = refineRandomized(refinement, settings, refine_rng, deadline);
    }
    outcome.final_refinement = refinement.stats();
    outcome.all_refinements.add(refinement.stats());
    outcome.parameters = refinement.parameters();
    if (result.solved) {
      outcome.solved = true;
      outcome.trajectories = refinement.trajectories();
      outcome.final_state = std::make_unique<GeometricState>(refinement.finalState());
      return finish("solved", "");
    }
    if (result.status == RefinementResult::Status::Timeout)
      return finish("timeout", result.message);
    if (result.last_failure) {
      for (const auto& fact :
           refinement.failureFacts(result.last_failure->op, result.last_failure->outcome)) {
        if (std::find(outcome.facts.begin(), outcome.facts.end(), fact) == outcome.facts.end()) {
          outcome.facts.push_back(fact);
        }
      }
      outcome.message = "last failure: " + refinement.operatorName(result.last_failure->op) + ": " +
                        result.last_failure->outcome.detail;
    } else {
      outcome.message = result.message;
    }
  }
  return finish("refinement_failed", "no valid refinement after " +
                                         std::to_string(outcome.task_plans) +
                                         " symbolic plan(s); " + outcome.message);
}

}  // namespace refinery
