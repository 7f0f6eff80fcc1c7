#pragma once
/// @file
/// Domain: the fifth plugin interface, the paper's "interface layer" between the task
/// planner and the geometry (Srivastava et al. 2014; Chitnis et al. 2016, Sec. III). A
/// domain reads a problem from the config (a scene and a goal), gives the PDDL domain and
/// problem for the facts learned so far, binds a symbolic plan to typed continuous
/// parameters and steps (a BoundPlan, which the refiners drive), runs each step with bound
/// values to trajectories or a failure, and translates a failure into symbolic facts.
/// Core's Pipeline (pipeline.h) runs the one loop over it for every domain.
///
/// Thread-safety: a Domain and the problems and plans it makes serve one thread.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/collision_world.h"
#include "refinery/deadline.h"
#include "refinery/geometric_state.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pddl/ast.h"
#include "refinery/plan_steps.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/rng.h"
#include "refinery/task_planner.h"

namespace refinery {

/// One problem of a domain: a scene, a goal, and what the domain decided about them.
class DomainProblem {
 public:
  DomainProblem() = default;
  DomainProblem(const DomainProblem&) = delete;
  DomainProblem& operator=(const DomainProblem&) = delete;
  virtual ~DomainProblem();

  /// For people, e.g. "1 obstruction(s), seed 7".
  virtual std::string description() const = 0;
  virtual std::shared_ptr<const Scene> scene() const = 0;
  /// The state the problem starts in.
  virtual GeometricState initialState() const = 0;
  /// The PDDL problem as a syntax tree (pddl::ProblemBuilder makes one), without learned
  /// facts: the pipeline checks it against the domain's PDDL once per run and adds the
  /// failure facts (such as "(obstructs can2 gp_can1_left can1)") to a copy of it for each
  /// plan, with no PDDL text written or parsed in between.
  virtual pddl::Problem pddlProblem() const = 0;
  /// Spells a plan's names as the problem writes them: PDDL folds case, so a task planner
  /// returns `a` for the scene's `A`. The pipeline calls it on every plan before anything
  /// else sees it. The default leaves the plan as it is.
  virtual void restoreNames(std::vector<PlanStep>& /*plan*/) const {}
  /// Why no symbolic plan exists, for people: one line per goal fact that cannot be
  /// achieved, e.g. "(at mug shelf_spot): no arm reaches shelf_spot from any base pose
  /// within 0.50 m of it". `unreachable_goals` are the goal atoms the task planner found
  /// unreachable (may be empty); `facts` the failure facts learned so far. Empty: the
  /// domain cannot say.
  virtual std::vector<std::string> explainNoPlan(
      const std::vector<std::string>& /*unreachable_goals*/,
      const std::vector<std::string>& /*facts*/) const {
    return {};
  }
};

/// Where a problem's settings come from (the config's `problem:` mapping).
struct ProblemSource {
  YAML::Node settings;
  std::string config_file;
  std::filesystem::path config_dir;
  std::uint64_t seed = 1;  ///< the seed a generator draws from unless `settings` fixes one
};

/// A parameter type a domain's plans may have, and the config key that may serve a whole
/// family of them ("grasp_pose" serves grasp_pose_left and grasp_pose_right).
/// One parameter type of a domain and what its values mean: samplers, pictures and learned
/// features read this (and a parameter's role, SampleContext::role), never the type's name.
struct ParameterTypeInfo {
  std::string type;
  std::string family;  ///< "" when none
  /// What parameters of this type are for: one of the domain's planRoles() (plan_steps.h:
  /// "grasp", "place", "base", ...). The Pipeline checks that each bound parameter of the
  /// type has it.
  std::string role;
  /// The frame the values are expressed in, for people: "the object's centre, world axes".
  std::string frame;
  /// One entry per component of a value, in order, with its unit: "x (m)". The Pipeline
  /// checks that each bound parameter of the type has this many dimensions.
  std::vector<std::string> coordinates;
};

/// What a domain keeps beside a collision world across the binds of one run (BindContext::
/// world_memo): each domain derives its own record, e.g. which objects it has attached there.
class WorldMemo {
 public:
  virtual ~WorldMemo();
};

/// What a bound plan uses while it is refined. Not owned.
struct BindContext {
  CollisionWorld* world = nullptr;  ///< holds the problem's scene
  MotionPlanner* motion_planner = nullptr;
  std::map<std::string, ParameterSampler*> samplers;  ///< by parameter type
  Deadline deadline = Deadline::never();
  Rng rng{1};  ///< the domain's own draws (IK restarts); the refiner's Rng draws the samples
  /// What the domain keeps beside `world` across the binds of one run (e.g. which objects
  /// it has attached to the robot there): the pipeline keeps one per world and passes it
  /// to every bind on that world; the domain fills it on first use. Null: none kept.
  std::unique_ptr<WorldMemo>* world_memo = nullptr;
};

/// A symbolic plan bound to geometric steps: the refiners' view (RefinementProblem) plus
/// what the pipeline and samplers need after and around refinement.
class BoundPlan : public RefinementProblem {
 public:
  ~BoundPlan() override;
  /// Whether the sampler of `param`'s type can enumerate, and its values (backtracking).
  bool canEnumerate(int param) const final;
  std::vector<ParameterValue> enumerate(int param) const final;
  /// The plan's steps, typed (what samplers see of the plan).
  virtual const std::vector<PlanStepInfo>& steps() const = 0;
  /// The context parameter `param`'s sampler sees.
  virtual SampleContext sampleContext(int param) const = 0;
  /// The trajectories of the steps planned so far, in order (all of them after a success).
  virtual std::vector<Trajectory> trajectories() const = 0;
  /// The state after the last step (valid after a success).
  virtual const GeometricState& finalState() const = 0;
  /// The symbolic facts a failure of step `op` means (raised to the task planner).
  virtual std::vector<std::string> failureFacts(std::size_t op,
                                                const StepOutcome& outcome) const = 0;

 protected:
  /// `samplers` by parameter type (BindContext::samplers): the Pipeline has checked that
  /// every type of the plan's free parameters has one.
  explicit BoundPlan(std::map<std::string, ParameterSampler*> samplers);
  /// The value the sampler of `param`'s type draws in sampleContext(param).
  ParameterValue draw(int param, Rng& rng) final;

 private:
  ParameterSampler& samplerOf(int param) const;

  std::map<std::string, ParameterSampler*> samplers_;
};

/// How trajectories fared when checked again in another collision world.
struct TrajectoryValidation {
  bool valid = true;
  std::size_t states_checked = 0;
  std::string first_failure;  ///< "(grasp ...) transit segment 3: l_forearm_link ~ can2"
};

class Domain {
 public:
  Domain() = default;
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;
  virtual ~Domain();

  /// The PDDL domain text, and the name it goes by in messages (its file).
  virtual std::string pddlDomain() const = 0;
  virtual std::string pddlSource() const = 0;
  /// Every parameter type this domain's plans can have for the run's robot.
  virtual std::vector<ParameterTypeInfo> parameterTypes() const = 0;
  /// The roles (plan_steps.h) its plan steps and parameters carry.
  virtual std::vector<std::string> planRoles() const = 0;

  /// Reads a problem (throws ConfigError naming the file, line and key). `world` holds
  /// nothing yet; the domain may fill it to check the problem (e.g. that every object and
  /// region can be reached, and from where), and must report at once, naming it, what no
  /// refinement could ever reach.
  virtual std::unique_ptr<DomainProblem> makeProblem(const ProblemSource& source,
                                                     CollisionWorld& world) const = 0;
  /// Puts `world`, which holds the problem's scene, into the problem's start state, with
  /// the contacts that state allows (a resting object on its table, say).
  virtual void syncToStart(const DomainProblem& problem, CollisionWorld& world) const = 0;
  /// Binds a symbolic plan of this domain's PDDL. Throws Error for an action it does not
  /// know and ConfigError for a parameter type no sampler serves.
  virtual std::unique_ptr<BoundPlan> bind(const DomainProblem& problem,
                                          const std::vector<PlanStep>& plan,
                                          const BindContext& context) const = 0;
  /// Re-checks trajectories densely in `world` (which holds the problem's scene; typically
  /// another plugin than the one that planned them), with the contacts the steps allow.
  virtual TrajectoryValidation validate(const DomainProblem& problem,
                                        const std::vector<Trajectory>& trajectories,
                                        CollisionWorld& world) const = 0;
};

}  // namespace refinery
