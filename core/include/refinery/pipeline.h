#pragma once
/// @file
/// Pipeline: the one TAMP loop of Refinery, for any domain. It loads the robot, the domain
/// and the plugins a RunConfig names; then for a problem of the domain it plans
/// symbolically, binds the plan (Domain::bind), refines it (randomized or backtracking),
/// and on failure adds the failure's symbolic facts and replans, bounded by max_replans
/// and a deadline (Chitnis et al. 2016, Sec. III; Srivastava et al. 2014). The CLI, the
/// trainer and the bench all drive this loop and nothing else. It names no plugin: what a
/// config leaves out comes from the default config (default_config.h).

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/domain.h"
#include "refinery/learning/rule_fit.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pddl/task.h"
#include "refinery/plugin_loader.h"
#include "refinery/refinement/refiner.h"
#include "refinery/run_config.h"
#include "refinery/task_planner.h"
#include "refinery/time_parameterization.h"

namespace refinery {

/// How a run ended.
enum class RunStatus {
  NotRun,              ///< nothing ran (a default RunOutcome)
  Solved,              ///< every step of the last plan refined
  RefinementFailed,    ///< replans used up without a valid refinement
  TaskPlanningFailed,  ///< no symbolic plan (the message says which goal facts and why)
  Timeout,             ///< the run's time limit passed
  /// The robot collides at its start state: nothing was planned; the message names the pairs.
  StartInCollision,
};
/// "not_run", "solved", "refinement_failed", "task_planning_failed", "timeout",
/// "start_in_collision": the names the JSON of a run and the bench use.
const char* toString(RunStatus status);
std::ostream& operator<<(std::ostream& out, RunStatus status);

/// One symbolic plan of a run and what its refinement made of it (`refinery run --json`'s
/// "history": where a run that replans a hundred times spent its time, and why).
struct TaskPlanRecord {
  std::size_t plan_length = 0;
  std::size_t facts_given = 0;  ///< failure facts the task planner was given for it
  bool reused = false;          ///< the plan of the same facts, refined again
  bool fact_reset = false;      ///< no plan for the facts: they were forgotten instead
  /// After its refinement the facts were forgotten: forget_facts_after refinements in a
  /// row raised none
  bool facts_forgotten = false;
  RefinementStats refinement;       ///< of its refinement (zero when fact_reset)
  std::string failed_step;          ///< the step that failed last ("" when solved or reset)
  std::string failure;              ///< how it failed
  std::vector<std::string> raised;  ///< the facts its failure added
};

/// What one run produced.
struct RunOutcome {
  bool solved = false;
  RunStatus status = RunStatus::NotRun;
  std::string message;
  std::vector<PlanStep> plan;  ///< the last symbolic plan (the one refined last)
  int task_plans = 0;          ///< symbolic plans made
  /// Times the learned facts were forgotten: together they left no plan (each start over
  /// is one of the task_plans), or forget_facts_after refinements in a row raised none
  int fact_resets = 0;
  double wall_time_s = 0.0;
  RefinementStats final_refinement;       ///< of the last plan's refinement (Table I's numbers)
  RefinementStats all_refinements;        ///< summed over every plan
  std::vector<std::string> facts;         ///< failure facts learned, in order
  std::vector<TaskPlanRecord> history;    ///< every symbolic plan, in order
  std::vector<PlanParameter> parameters;  ///< the last refinement's values
  std::vector<Trajectory> trajectories;   ///< valid when solved; timed (Trajectory::times)
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<GeometricState> initial_state;
  std::unique_ptr<GeometricState> final_state;  ///< valid when solved
};

/// How run() refines, beyond the config.
struct RunOptions {
  /// Training (Chitnis et al. 2016, Sec. V-B) when > 0: refine the first symbolic plan
  /// only, by randomized refinement that goes on after a valid refinement (one parameter
  /// forcibly resampled) until this many resamples (L) are spent.
  std::size_t training_resamples = 0;
  /// Samplers to use instead of the configured ones, by parameter type (the trainer's
  /// warm start refines with the reference sampler); they must outlive the run.
  std::map<std::string, ParameterSampler*> sampler_overrides;
  /// Refine with Algorithm 1's fixed rules even where the config has learned ones (the
  /// data the rules are fitted from).
  bool fixed_rules = false;
  /// When set, every randomized refinement of the run is appended, iteration by iteration.
  std::vector<RefinementTrace>* traces = nullptr;
};

/// A symbolic plan bound to its steps, with the world and planner its refinement uses
/// (for looking at samplers in their real contexts, e.g. `refinery plot-sampler`).
struct FirstPlan {
  std::vector<PlanStep> plan;
  PluginPtr<CollisionWorld> world;
  PluginPtr<MotionPlanner> motion_planner;
  std::unique_ptr<BoundPlan> bound;  ///< refers to the problem and the above
};

class Pipeline {
 public:
  /// Loads everything the config names. Throws ConfigError/ModelError/PddlError/PluginError.
  Pipeline(const RunConfig& config, PluginLoader& loader);
  ~Pipeline();

  /// The problem the config describes (a generator's `seed` defaults to `seed`), checked
  /// by the domain: what cannot be reached is a ConfigError naming it.
  std::unique_ptr<DomainProblem> problem(std::uint64_t seed) const;
  /// One run. Reproducible from (config, problem, seed). `observer` sees every sample and
  /// motion-planning outcome (learning).
  RunOutcome run(const DomainProblem& problem, std::uint64_t seed, Deadline deadline,
                 RefinementObserver* observer = nullptr, const RunOptions& options = {});
  /// Plans `problem` symbolically (no failure facts) and binds the plan. `problem` must
  /// outlive the result. Throws Error when there is no symbolic plan.
  FirstPlan bindFirstPlan(const DomainProblem& problem, std::uint64_t seed, Deadline deadline);
  /// The problem's PDDL task, without learned facts: the domain's PDDL (parsed once) and
  /// problem.pddlProblem(). Throws PddlError when the problem does not fit the domain.
  pddl::Task task(const DomainProblem& problem) const;

  const RunConfig& config() const { return config_; }
  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  const Domain& domain() const { return *domain_; }
  /// The sampler serving each parameter type.
  const std::map<std::string, ParameterSampler*>& samplers() const { return samplers_by_type_; }
  /// The samplers by the config's key under `samplers:` (e.g. "grasp_pose"); the config's
  /// `weights:` file has been loaded into the learnable ones.
  const std::map<std::string, ParameterSampler*>& samplersByKey() const { return samplers_by_key_; }
  /// Creates a collision world of `plugin` (e.g. for validation), or of the configured one.
  PluginPtr<CollisionWorld> makeWorld(const std::string& plugin, const YAML::Node& settings) const;
  PluginPtr<CollisionWorld> makeWorld() const;
  /// Creates a sampler of `spec` (e.g. the reference of a warm start), seeded as the
  /// configured ones.
  PluginPtr<ParameterSampler> makeSampler(const PluginSpec& spec) const;
  /// The learned refinement rules of the config's weights file (empty when it has none).
  const RefinementRules& refinementRules() const { return rules_; }
  /// A ConfigError naming the config and the key when a refinement rule is `learned` but no
  /// rules were loaded (run() checks it before refining; `refinery check` too).
  void checkLearnedRulesLoaded() const;
  /// Creates the configured motion planner, seeded with `seed`.
  PluginPtr<MotionPlanner> makeMotionPlanner(std::uint64_t seed) const;

 private:
  PluginContext contextFor(const std::string& key_path, std::uint64_t seed) const;
  /// "refinement.return_rule", "refinement.resample_rule" or both: the learned ones.
  std::string learnedRuleKeys() const;
  void loadSamplers();
  /// Each bound parameter has its type's declared role and dimensions (Error otherwise).
  void checkDeclaredSemantics(const BoundPlan& bound) const;
  /// domain_->bind, its ConfigErrors (keys of this config) prefixed with the config file;
  /// then checkDeclaredSemantics and that every free parameter's type has a sampler.
  std::unique_ptr<BoundPlan> bind(const DomainProblem& problem, const std::vector<PlanStep>& plan,
                                  const BindContext& context) const;

  RunConfig config_;
  PluginLoader& loader_;
  std::shared_ptr<const RobotModel> robot_;
  MotionLimits timing_limits_;  ///< of every variable, for the final trajectories
  PluginPtr<Domain> domain_;
  std::vector<std::string> plan_roles_;
  PluginPtr<TaskPlanner> task_planner_;
  PluginPtr<MotionPlanner> motion_planner_;
  std::vector<PluginPtr<ParameterSampler>> samplers_;
  std::map<std::string, ParameterSampler*> samplers_by_type_;
  std::map<std::string, ParameterSampler*> samplers_by_key_;
  std::map<std::string, ParameterTypeInfo> type_info_;  ///< the domain's, by type
  pddl::Domain pddl_domain_;                            ///< domain_->pddlDomain(), parsed
  RefinementRules rules_;                               ///< of the weights file
};

}  // namespace refinery
