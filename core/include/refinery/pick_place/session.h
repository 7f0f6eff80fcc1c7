#pragma once
/// @file
/// PickPlaceSession: one run of the TAMP loop (DESIGN.md, "Data flow") for the pick-place
/// domain. It loads the robot, the domain and the plugins a RunConfig names, then for a
/// problem: plans symbolically, binds the plan to operators, refines it (randomized or
/// backtracking), and on failure adds the failure's symbolic facts and replans, bounded by
/// max_replans and a deadline.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/inverse_kinematics.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pick_place/geometric_state.h"
#include "refinery/pick_place/pick_place_refinement.h"
#include "refinery/pick_place/problem.h"
#include "refinery/plugin_loader.h"
#include "refinery/refinement/refiner.h"
#include "refinery/run_config.h"
#include "refinery/task_planner.h"

namespace refinery {

/// What one run produced.
struct RunOutcome {
  bool solved = false;
  /// "solved", "refinement_failed" (replans used up), "task_planning_failed", "timeout",
  /// "start_in_collision" (the initial state collides: nothing was planned; message names
  /// the pairs)
  std::string status;
  std::string message;
  std::vector<PlanStep> plan;  ///< the last symbolic plan (the one refined last)
  int task_plans = 0;          ///< symbolic plans made
  double wall_time_s = 0.0;
  RefinementStats final_refinement;       ///< of the last plan's refinement (Table I's numbers)
  RefinementStats all_refinements;        ///< summed over every plan
  std::vector<std::string> facts;         ///< failure facts learned, in order
  std::vector<PlanParameter> parameters;  ///< the last refinement's values
  std::vector<Trajectory> trajectories;   ///< valid when solved
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<GeometricState> initial_state;
  std::unique_ptr<GeometricState> final_state;  ///< valid when solved
};

/// How run() refines, beyond the config.
struct SessionRunOptions {
  /// Training (PAPER.md, Section V-B) when > 0: refine the first symbolic plan only, by
  /// randomized refinement that goes on after a valid refinement (one parameter forcibly
  /// resampled) until this many resamples (L) are spent.
  std::size_t training_resamples = 0;
};

/// A symbolic plan bound to operators, with the world and planner its refinement uses
/// (for looking at samplers in their real contexts, e.g. `refinery plot-sampler`).
struct BoundPlan {
  std::vector<PlanStep> plan;
  PluginPtr<CollisionWorld> world;
  PluginPtr<MotionPlanner> motion_planner;
  std::unique_ptr<GeometricState> initial;
  std::unique_ptr<PickPlaceRefinement> refinement;  ///< refers to the problem and the above
};

class PickPlaceSession {
 public:
  /// Loads everything the config names. Throws ConfigError/ModelError/PddlError/PluginError.
  PickPlaceSession(const RunConfig& config, PluginLoader& loader);
  ~PickPlaceSession();

  /// The problem the config describes (a scenario's `seed` defaults to `seed`).
  PickPlaceProblem problem(std::uint64_t seed) const;
  /// One run. Reproducible from (config, problem, seed). `observer` sees every sample and
  /// motion-planning outcome (learning).
  RunOutcome run(const PickPlaceProblem& problem, std::uint64_t seed, Deadline deadline,
                 RefinementObserver* observer = nullptr);
  RunOutcome run(const PickPlaceProblem& problem, std::uint64_t seed, Deadline deadline,
                 RefinementObserver* observer, const SessionRunOptions& options);
  /// Plans `problem` symbolically (no failure facts) and binds the plan to operators.
  /// `problem` must outlive the result. Throws Error when there is no symbolic plan.
  BoundPlan bindFirstPlan(const PickPlaceProblem& problem, std::uint64_t seed, Deadline deadline);

  const RunConfig& config() const { return config_; }
  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  const std::vector<ArmInfo>& arms() const { return arms_; }
  /// The domain file's text, as read once at construction.
  const std::string& domainText() const { return domain_text_; }
  /// The sampler serving each parameter type.
  const std::map<std::string, ParameterSampler*>& samplers() const { return samplers_by_type_; }
  /// The samplers by the config's key under `samplers:` (e.g. "grasp_pose"); the config's
  /// `weights:` file has been loaded into the learnable ones.
  const std::map<std::string, ParameterSampler*>& samplersByKey() const { return samplers_by_key_; }
  /// Creates a collision world of the configured plugin (e.g. for validation).
  PluginPtr<CollisionWorld> makeWorld(const std::string& plugin, const YAML::Node& settings) const;
  /// Creates the configured motion planner, seeded with `seed`.
  PluginPtr<MotionPlanner> makeMotionPlanner(std::uint64_t seed) const;

 private:
  RunConfig config_;
  PluginLoader& loader_;
  std::shared_ptr<const RobotModel> robot_;
  std::string domain_text_;
  std::vector<ArmInfo> arms_;
  PluginPtr<TaskPlanner> task_planner_;
  PluginPtr<MotionPlanner> motion_planner_;
  std::vector<PluginPtr<ParameterSampler>> samplers_;
  std::map<std::string, ParameterSampler*> samplers_by_type_;
  std::map<std::string, ParameterSampler*> samplers_by_key_;
  std::map<std::string, IkSolver> ik_;

  PickPlaceResources resourcesFor(CollisionWorld& world, MotionPlanner& planner, Deadline deadline);
};

/// The state a problem starts in: the robot as the scene's robot section sets it.
GeometricState initialState(const PickPlaceProblem& problem,
                            const std::shared_ptr<const RobotModel>& robot);

}  // namespace refinery
