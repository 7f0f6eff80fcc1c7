// The one TAMP loop: plan -> bind -> refine -> facts -> replan, for any domain.
#include "refinery/pipeline.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/learning/weights_file.h"
#include "refinery/pddl/task.h"
#include "refinery/robot_model.h"
#include "refinery/trajectory_timing.h"

namespace refinery {

namespace {

/// "a <-> b, c <-> d" of the contacts that involve the robot (contacts between two scene
/// bodies, such as walls that meet, are the scene's own and never a start collision).
std::string robotContacts(const CollisionReport& report, const Scene& scene) {
  std::string pairs;
  for (const Contact& c : report.contacts) {
    if (scene.bodyIndex(c.body_a) >= 0 && scene.bodyIndex(c.body_b) >= 0) continue;
    pairs += (pairs.empty() ? "" : ", ") + c.body_a + " <-> " + c.body_b;
  }
  return pairs;
}

/// "unsolvable the goal can never hold; (at can1 target): no arm reaches ...": the
/// planner's status and message, then what the domain says of each goal fact that cannot
/// be achieved (or the planner's unreachable goal atoms when the domain cannot say).
std::string noPlanMessage(const DomainProblem& problem, const TaskPlanResult& plan,
                          const std::vector<std::string>& facts) {
  std::string message = std::string(toString(plan.status)) + " " + plan.message;
  std::vector<std::string> reasons = problem.explainNoPlan(plan.unreachable_goals, facts);
  if (reasons.empty()) {
    for (const auto& goal : plan.unreachable_goals)
      reasons.push_back(goal + ": no action achieves it, even ignoring deletes");
  }
  for (const auto& reason : reasons) message += "; " + reason;
  return message;
}

/// Algorithm 1's settings from the config, with the give-up rules' news (refiner.h): what a
/// failure of `bound` would add to `facts`, the task planner's, each piece's facts kept in
/// `facts_of_news` for raising.
RandomizedRefinementSettings randomizedSettings(
    const RefinementSettings& config, const BoundPlan& bound, const pddl::Task& task,
    const std::vector<std::string>& facts,
    std::map<std::string, std::vector<std::string>>& facts_of_news) {
  RandomizedRefinementSettings settings;
  settings.max_iterations = static_cast<std::size_t>(config.max_iterations);
  settings.return_after_repeats = static_cast<std::size_t>(config.return_after_repeats);
  settings.raise_most_frequent = config.raise == "most_frequent";
  settings.news = [&bound, &task, &facts, &facts_of_news](const RefinementFailure& failure) {
    std::string news;
    std::vector<std::string> fresh;
    for (auto& fact : bound.failureFacts(failure.op, failure.outcome)) {
      if (!task.declaresPredicateOf(fact) ||
          std::find(facts.begin(), facts.end(), fact) != facts.end())
        continue;
      news += fact;
      fresh.push_back(std::move(fact));
    }
    if (!news.empty()) facts_of_news[news] = std::move(fresh);
    return news;
  };
  return settings;
}

}  // namespace

Pipeline::Pipeline(const RunConfig& config, PluginLoader& loader)
    : config_(config), loader_(loader) {
  if (config_.robot.empty())
    throw ConfigError(config_.file.string() + ": missing required key 'robot'");
  RobotLoadOptions robot_options;
  robot_options.srdf = config_.srdf;
  robot_ = RobotModel::load(config_.robot, robot_options);
  timing_limits_ = robotTimingLimits(*robot_, config_.timing);  // a bad `timing:` fails early
  domain_ = loader_.create<Domain>(config_.domain.plugin, config_.domain.settings,
                                   contextFor(config_.domain.key_path, config_.seed));
  plan_roles_ = domain_->planRoles();
  // Parsed once: each plan's task is this domain with the problem's tree and the facts.
  pddl_domain_ = pddl::Task::parseDomain(domain_->pddlDomain(), domain_->pddlSource());
  task_planner_ =
      loader_.create<TaskPlanner>(config_.task_planner.plugin, config_.task_planner.settings,
                                  contextFor(config_.task_planner.key_path, config_.seed));
  // Created here once so that a bad setting fails early; run() makes one per run, seeded
  // with the run's seed, so that --seed changes the planner's random draws too.
  motion_planner_ = makeMotionPlanner(config_.seed);
  loadSamplers();
  if (!config_.weights.empty()) {
    const WeightsFile weights = WeightsFile::read(config_.weights);
    loadWeights(weights, config_.weights.string(), samplers_by_key_);
    rules_ = weights.rules;
    if (config_.refinement.learnedRules() && rules_.empty()) {
      throw ConfigError(config_.weights.string() + ": no refinement_rules, but " +
                        config_.file.string() + " has " + learnedRuleKeys() +
                        ": learned; train with this config to fit them");
    }
  }
}

Pipeline::~Pipeline() = default;

void Pipeline::checkLearnedRulesLoaded() const {
  if (!config_.refinement.learnedRules() || !rules_.empty()) return;
  throw ConfigError(config_.file.string() + ": " + learnedRuleKeys() +
                    ": learned needs a weights file with refinement_rules (weights:); train "
                    "with this config to fit them");
}

std::string Pipeline::learnedRuleKeys() const {
  const RefinementSettings& r = config_.refinement;
  std::string keys;
  if (r.return_rule == "learned") keys = "refinement.return_rule";
  if (r.resample_rule == "learned")
    keys += (keys.empty() ? "" : ", ") + std::string("refinement.resample_rule");
  return keys;
}

PluginContext Pipeline::contextFor(const std::string& key_path, std::uint64_t seed) const {
  PluginContext ctx;
  ctx.config_dir = config_.dir;
  ctx.config_file = config_.file.string();
  ctx.key_path = key_path;
  ctx.robot = robot_;
  ctx.seed = seed;
  if (domain_) ctx.plan_roles = plan_roles_;
  return ctx;
}

void Pipeline::loadSamplers() {
  // One sampler per configured entry; a type without its own entry is served by the entry
  // of its family ("grasp_pose" serves grasp_pose_left and grasp_pose_right).
  for (const auto& [key, spec] : config_.samplers) {
    samplers_.push_back(loader_.create<ParameterSampler>(spec.plugin, spec.settings,
                                                         contextFor(spec.key_path, config_.seed)));
    samplers_by_key_[key] = samplers_.back().get();
  }
  const std::vector<ParameterTypeInfo> types = domain_->parameterTypes();
  // A sampler for a type no parameter has (a typo such as grasp_poses) would be ignored
  // silently and the type it was meant for served by nothing.
  std::set<std::string> known;
  for (const auto& t : types) {
    known.insert(t.type);
    if (!t.family.empty()) known.insert(t.family);
  }
  for (const auto& [key, spec] : config_.samplers) {
    if (known.count(key) != 0) continue;
    std::string valid;
    for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + k;
    throw ConfigError(nodeLocation(config_.file.string(), spec.settings) + ": " + spec.key_path +
                      ": no parameter of domain '" + config_.domain.plugin + "' has type '" + key +
                      "' (valid: " + valid + ")");
  }
  for (const auto& t : types) {
    type_info_[t.type] = t;
    auto it = samplers_by_key_.find(t.type);
    if (it == samplers_by_key_.end() && !t.family.empty()) it = samplers_by_key_.find(t.family);
    if (it != samplers_by_key_.end()) samplers_by_type_[t.type] = it->second;
  }
}

PluginPtr<ParameterSampler> Pipeline::makeSampler(const PluginSpec& spec) const {
  return loader_.create<ParameterSampler>(spec.plugin, spec.settings,
                                          contextFor(spec.key_path, config_.seed));
}

PluginPtr<MotionPlanner> Pipeline::makeMotionPlanner(std::uint64_t seed) const {
  return loader_.create<MotionPlanner>(config_.motion_planner.plugin,
                                       config_.motion_planner.settings,
                                       contextFor(config_.motion_planner.key_path, seed));
}

PluginPtr<CollisionWorld> Pipeline::makeWorld(const std::string& plugin,
                                              const YAML::Node& settings) const {
  return loader_.create<CollisionWorld>(plugin, settings,
                                        contextFor(config_.collision_world.key_path, config_.seed));
}

PluginPtr<CollisionWorld> Pipeline::makeWorld() const {
  return makeWorld(config_.collision_world.plugin, config_.collision_world.settings);
}

std::unique_ptr<DomainProblem> Pipeline::problem(std::uint64_t seed) const {
  if (!config_.problem.settings.IsDefined() || config_.problem.settings.IsNull()) {
    throw ConfigError(config_.file.string() + ": missing required key 'problem'");
  }
  ProblemSource source;
  source.settings = config_.problem.settings;
  source.config_file = config_.file.string();
  source.config_dir = config_.dir;
  source.seed = seed;
  const PluginPtr<CollisionWorld> world = makeWorld();
  return domain_->makeProblem(source, *world);
}

std::unique_ptr<BoundPlan> Pipeline::bind(const DomainProblem& problem,
                                          const std::vector<PlanStep>& plan,
                                          const BindContext& context) const {
  std::unique_ptr<BoundPlan> bound;
  try {
    bound = domain_->bind(problem, plan, context);
  } catch (const ConfigError& e) {
    // The domain knows the key, not the file.
    const std::string file = config_.file.string();
    if (std::string_view(e.what()).substr(0, file.size()) == file) throw;
    throw ConfigError(file + ": " + e.what());
  }
  checkDeclaredSemantics(*bound);
  // Every free parameter is drawn by the sampler of its type: one missing is the config's
  // fault, said before refinement starts (once here, for every domain).
  for (const PlanParameter& p : bound->parameters()) {
    if (p.fixed || context.samplers.count(p.type) != 0) continue;
    std::string configured;
    for (const auto& [type, sampler] : context.samplers)
      configured += (configured.empty() ? "" : ", ") + type;
    const auto info = type_info_.find(p.type);
    const std::string add =
        info != type_info_.end() && !info->second.family.empty() && info->second.family != p.type
            ? p.type + " or " + info->second.family
            : p.type;
    throw ConfigError(config_.file.string() +
                      ": plugins.samplers: no sampler for parameter type '" + p.type + "' (of " +
                      p.name + "); configured: " + (configured.empty() ? "none" : configured) +
                      "; add " + add + " with the sampler plugin that should draw it");
  }
  return bound;
}

void Pipeline::checkDeclaredSemantics(const BoundPlan& bound) const {
  // A bound parameter that contradicts its type's declaration is the domain's bug: samplers
  // and pictures would read its values wrongly.
  for (const PlanParameter& p : bound.parameters()) {
    const auto info = type_info_.find(p.type);
    if (info == type_info_.end()) continue;  // a fixed value of a type no sampler serves
    const ParameterTypeInfo& t = info->second;
    const std::string where =
        "domain '" + config_.domain.plugin + "': parameter " + p.name + " of type '" + p.type + "'";
    if (!t.role.empty() && p.role != t.role)
      throw Error(where + " has role '" + p.role + "', its type declares '" + t.role + "'");
    if (!t.coordinates.empty() && !p.fixed &&
        static_cast<std::size_t>(p.bounds.dimension()) != t.coordinates.size()) {
      throw Error(where + " has " + std::to_string(p.bounds.dimension()) +
                  " dimensions, its type declares " + std::to_string(t.coordinates.size()));
    }
  }
}

pddl::Task Pipeline::task(const DomainProblem& problem) const {
  return pddl::Task(pddl_domain_, problem.pddlProblem());
}

FirstPlan Pipeline::bindFirstPlan(const DomainProblem& problem, std::uint64_t seed,
                                  Deadline deadline) {
  FirstPlan first;
  TaskPlanResult plan = task_planner_->plan(task(problem), deadline);
  if (!plan.solved()) {
    throw Error("no symbolic plan for " + problem.description() + ": " +
                noPlanMessage(problem, plan, {}));
  }
  problem.restoreNames(plan.plan);
  first.plan = plan.plan;
  first.world = makeWorld();
  populateCollisionWorld(problem.initialState().scene, *first.world);
  first.motion_planner = makeMotionPlanner(seed);
  BindContext context;
  context.world = first.world.get();
  context.motion_planner = first.motion_planner.get();
  context.samplers = samplers_by_type_;
  context.deadline = deadline;
  context.rng = Rng(seed).fork("ik");
  first.bound = bind(problem, first.plan, context);
  return first;
}

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::NotRun: return "not_run";
    case RunStatus::Solved: return "solved";
    case RunStatus::RefinementFailed: return "refinement_failed";
    case RunStatus::TaskPlanningFailed: return "task_planning_failed";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::StartInCollision: return "start_in_collision";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& out, RunStatus status) {
  return out << toString(status);
}

RunOutcome Pipeline::run(const DomainProblem& problem, std::uint64_t seed, Deadline deadline,
                         RefinementObserver* observer, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  deadline = deadline.capped(config_.refinement.time_limit_s);
  RunOutcome outcome;
  outcome.scene = problem.scene();
  const GeometricState initial = problem.initialState();
  outcome.initial_state = std::make_unique<GeometricState>(initial);
  Rng rng(seed);

  PluginPtr<CollisionWorld> world = makeWorld();
  populateCollisionWorld(initial.scene, *world);
  const PluginPtr<MotionPlanner> motion_planner = makeMotionPlanner(seed);

  auto finish = [&](RunStatus status, std::string message) {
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
    domain_->syncToStart(problem, *probe);
    CollisionReport report;
    if (probe->inCollision(&report)) {
      const std::string pairs = robotContacts(report, *problem.scene());
      if (!pairs.empty() || report.contacts.empty()) {
        return finish(RunStatus::StartInCollision,
                      "the robot is in collision at its start state: " +
                          (pairs.empty() ? std::string("no pair reported") : pairs));
      }
    }
  }

  std::unique_ptr<WorldMemo> world_memo;
  BindContext context;
  context.world = world.get();
  context.motion_planner = motion_planner.get();
  context.samplers = samplers_by_type_;
  for (const auto& [type, sampler] : options.sampler_overrides) context.samplers[type] = sampler;
  context.deadline = deadline;
  context.world_memo = &world_memo;

  const bool training = options.training_resamples > 0;
  const int max_replans = training ? 0 : config_.refinement.max_replans;
  const pddl::Task base_task = task(problem);
  // The failure facts the task planner is given; outcome.facts keeps every one learned.
  std::vector<std::string> facts;
  // The plan found for each set of facts: a refinement that fails without a new fact (or
  // after a reset) refines the same plan again with fresh samples, without planning again.
  std::map<std::vector<std::string>, TaskPlanResult> plans_by_facts;
  int refinements_without_news = 0;  // in a row, for forget_facts_after
  for (int attempt = 0; attempt <= max_replans; ++attempt) {
    if (deadline.expired()) return finish(RunStatus::Timeout, "the time limit passed");
    TaskPlanResult plan;
    TaskPlanRecord& record = outcome.history.emplace_back();
    record.facts_given = facts.size();
    if (const auto known = plans_by_facts.find(facts); known != plans_by_facts.end()) {
      plan = known->second;
      record.reused = true;
    } else {
      pddl::Task with_facts = base_task;  // no PDDL text is written or parsed again
      for (const auto& fact : facts) with_facts.addInitFact(fact);
      plan = task_planner_->plan(with_facts, deadline);
      if (plan.solved()) plans_by_facts[facts] = plan;
    }
    ++outcome.task_plans;
    if (!plan.solved()) {
      // The facts hold of the values refinement tried, not of every value: when together
      // they leave no plan, or none the planner finds within its own time limit (its
      // `time_limit` setting, with time left for the run), they are forgotten and planning
      // starts over, refined with fresh samples (the interface layer's reset, Srivastava
      // et al. 2014). Without facts the problem is the first one, which had a plan.
      const bool planner_gave_up = plan.status == TaskPlanStatus::Unsolvable ||
                                   (plan.status == TaskPlanStatus::Timeout && !deadline.expired());
      if (planner_gave_up && !facts.empty()) {
        record.fact_reset = true;
        facts.clear();
        ++outcome.fact_resets;
        continue;
      }
      if (plan.status == TaskPlanStatus::Timeout)
        return finish(RunStatus::Timeout, "task planning ran out of time");
      return finish(RunStatus::TaskPlanningFailed,
                    "no symbolic plan: " + noPlanMessage(problem, plan, facts));
    }
    problem.restoreNames(plan.plan);
    outcome.plan = plan.plan;
    record.plan_length = plan.plan.size();

    context.rng = rng.fork("ik").fork(static_cast<std::uint64_t>(attempt));
    const std::unique_ptr<BoundPlan> bound = bind(problem, plan.plan, context);
    bound->setObserver(observer);
    Rng refine_rng = rng.fork("refine").fork(static_cast<std::uint64_t>(attempt));
    RefinementResult result;
    std::map<std::string, std::vector<std::string>> facts_of_news;  // what each news said
    if (training) {
      RandomizedRefinementSettings settings;
      settings.continue_after_success = true;
      settings.max_resamples = options.training_resamples;
      // Every iteration but the last ends in a resample: L + 1 iterations spend the budget.
      settings.max_iterations = options.training_resamples + 1;
      result = refineRandomized(*bound, settings, refine_rng, deadline);
    } else if (config_.refinement.algorithm == "backtracking") {
      BacktrackingSettings settings;
      settings.max_iterations = static_cast<std::size_t>(config_.refinement.max_iterations);
      result = refineBacktracking(*bound, settings, deadline);
    } else {
      RandomizedRefinementSettings settings =
          randomizedSettings(config_.refinement, *bound, base_task, facts, facts_of_news);
      if (!options.fixed_rules && config_.refinement.learnedRules()) {
        checkLearnedRulesLoaded();
        // The last two plans max_replans allows are refined to the fixed limit: returning
        // from the last would end the run, and from the one before it would leave a single
        // plan for the facts it raised (or none, when they leave no plan and are reset).
        if (config_.refinement.return_rule == "learned" && attempt + 1 < max_replans)
          settings.return_after_stall = rules_.stall_patience;
        if (config_.refinement.resample_rule == "learned") settings.resample_rules = &rules_;
      }
      RefinementTrace trace;
      if (options.traces != nullptr) {
        trace.operators = bound->operatorCount();
        settings.on_iteration = [&trace](const RefinementIteration& it) {
          trace.iterations.push_back(it);
        };
      }
      result = refineRandomized(*bound, settings, refine_rng, deadline);
      if (options.traces != nullptr) {
        trace.solved = result.solved;
        options.traces->push_back(std::move(trace));
      }
    }
    outcome.final_refinement = bound->stats();
    outcome.all_refinements.add(bound->stats());
    record.refinement = bound->stats();
    outcome.parameters = bound->parameters();
    if (result.solved) {
      outcome.solved = true;
      outcome.trajectories = bound->trajectories();
      for (Trajectory& t : outcome.trajectories) timeTrajectory(t, *robot_, timing_limits_);
      outcome.final_state = std::make_unique<GeometricState>(bound->finalState());
      return finish(RunStatus::Solved, "");
    }
    if (result.status == RefinementResult::Status::Timeout)
      return finish(RunStatus::Timeout, result.message);
    const std::size_t facts_before = facts.size();
    if (result.last_failure) {
      const std::vector<std::string> raised =
          result.most_frequent_news.empty()
              ? bound->failureFacts(result.last_failure->op, result.last_failure->outcome)
              : facts_of_news.at(result.most_frequent_news);
      for (const auto& fact : raised) {
        // A domain file that predates a kind of fact (a `pddl:` variant) cannot be told it;
        // the fact is still reported.
        if (base_task.declaresPredicateOf(fact) &&
            std::find(facts.begin(), facts.end(), fact) == facts.end())
          facts.push_back(fact);
        if (std::find(outcome.facts.begin(), outcome.facts.end(), fact) == outcome.facts.end())
          outcome.facts.push_back(fact);
      }
      record.failed_step = bound->operatorName(result.last_failure->op);
      record.failure = result.last_failure->outcome.detail;
      record.raised = raised;
      outcome.message = "last failure: " + record.failed_step + ": " + record.failure;
    } else {
      outcome.message = result.message;
    }
    // The same facts refined again and again, each refinement raising none: what fails is
    // something they cannot say, and more of the same plan will not mend it. Forget them.
    refinements_without_news = facts.size() > facts_before ? 0 : refinements_without_news + 1;
    const int forget_after = config_.refinement.forget_facts_after;
    if (forget_after > 0 && refinements_without_news >= forget_after && !facts.empty()) {
      facts.clear();
      ++outcome.fact_resets;
      record.facts_forgotten = true;
      refinements_without_news = 0;
    }
  }
  return finish(RunStatus::RefinementFailed, "no valid refinement after " +
                                                 std::to_string(outcome.task_plans) +
                                                 " symbolic plan(s); " + outcome.message);
}

}  // namespace refinery
