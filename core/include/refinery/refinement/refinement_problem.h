#pragma once
/// @file
/// The high-level plan as the refiners see it (the "HLP" of Algorithm 1): a sequence of
/// operators and the continuous parameters they use. The refiners (randomized and
/// backtracking) only choose which parameter to (re)sample and in what order; everything
/// geometric — sampling, IK feasibility, motion planning, precondition checks — happens
/// behind this interface, so the refiners can be tested on hand-made problems.
///
/// Indices, everywhere: a parameter is an `int` into parameters() (-1 means none, as in
/// PlanStepInfo), an operator a `std::size_t` below operatorCount().

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/collision_world.h"
#include "refinery/parameter_sampler.h"
#include "refinery/rng.h"

namespace refinery {

/// One continuous parameter of the plan: a symbolic pose reference and its current value.
struct PlanParameter {
  std::string name;    ///< the symbol, e.g. "gp_can1_left"
  std::string type;    ///< the parameter type (one sampler per type), e.g. "grasp_pose_left"
  std::string target;  ///< what it refers to, e.g. "can1"
  std::string role;    ///< what it is for (plan_steps.h: "grasp", "place", "base", ...)
  Bounds bounds;       ///< where its values lie
  Pose frame = Pose::Identity();  ///< world pose of the bounds' frame
  bool fixed = false;             ///< a given value (e.g. where the robot starts): never resampled
  bool assigned = false;
  ParameterValue value;
};

/// What motion planning one operator gave.
struct StepOutcome {
  enum class Kind { Success, MotionFailure, PreconditionViolation };
  Kind kind = Kind::Success;
  /// For a precondition violation: the parameters the violated predicate involves.
  std::vector<int> violated_parameters;
  std::string detail;     ///< what failed, for people ("trajectory collides: l_gripper ~ can2")
  std::string predicate;  ///< the violated predicate, e.g. "(collision-free trajectory)"
  CollisionReport collisions;  ///< what collided, where known (feeds symbolic failure facts)
  bool ok() const { return kind == Kind::Success; }
};

/// Exact counters of one refinement.
struct RefinementStats {
  std::size_t iterations = 0;  ///< passes of MOTIONPLAN over the plan
  std::size_t resamples = 0;   ///< calls of resample (Algorithm 1, lines 11 and 14)
  std::size_t samples = 0;     ///< values drawn from samplers (incl. IK-infeasible ones)
  std::size_t ik_calls = 0;    ///< IK feasibility checks
  std::size_t ik_failures = 0;
  std::size_t mp_calls = 0;  ///< calls of MotionPlanner::plan
  double mp_time_s = 0.0;    ///< time inside those calls
  std::size_t mp_failures = 0;
  std::size_t precondition_violations = 0;
  /// The work beside the planner calls, so that comparisons with planners that have no
  /// such pre-check are fair: straight pieces (a grasp's approach and lift, a putdown's
  /// place and retreat) checked before a transit, and collision checks of those pieces and
  /// of the planner calls together. Counted by the domain's operators (0 if they do not).
  std::size_t straight_checks = 0;
  std::size_t collision_checks = 0;
  void add(const RefinementStats& other);
};

class RefinementProblem;

/// Hooks for learning (Chitnis et al. 2016, Sec. V-A): every sample and every motion-planning
/// outcome, in the order they happen.
class RefinementObserver {
 public:
  virtual ~RefinementObserver();
  /// A refiner starts on `problem` (its parameters and operators are valid until the
  /// refiner returns); the indices of the other hooks refer to it.
  virtual void onStart(const RefinementProblem& /*problem*/) {}
  /// A value was drawn for parameter `param` and checked for IK feasibility.
  virtual void onSample(int /*param*/, bool /*ik_feasible*/) {}
  /// Motion planning of operator `op` was attempted (a real call, not a cached result).
  virtual void onMotion(std::size_t /*op*/, const StepOutcome& /*outcome*/) {}
  /// Operator `op` was planned and checked, with or without a planner call (a cached
  /// result is not told again): after onMotion, when that is told too.
  virtual void onStep(std::size_t /*op*/, const StepOutcome& /*outcome*/) {}
  /// A resample of parameter `param` is about to happen (after a failure).
  virtual void onResample(int /*param*/) {}
};

/// What planning one operator did, as a problem reports it to RefinementProblem::motionPlan,
/// which counts it.
struct StepPlanning {
  StepOutcome outcome;
  /// The result of an earlier call, returned again because its inputs did not change:
  /// nothing is counted for it.
  bool reused = false;
  /// Calls of MotionPlanner::plan made for it (0 for a step refused before any call).
  int planner_calls = 0;
  double planner_time_s = 0.0;       ///< time inside those calls
  std::size_t straight_checks = 0;   ///< see RefinementStats
  std::size_t collision_checks = 0;  ///< see RefinementStats
};

/// The refiners' view of a plan. The public sampling and planning calls are not virtual:
/// they keep the counters (stats) and tell the observer, the same for every problem, and
/// call the protected hooks a problem implements (draw, feasible, planStep). Learning and
/// the Table I counts rely on that bookkeeping, so no problem can forget it.
class RefinementProblem {
 public:
  virtual ~RefinementProblem();

  virtual std::size_t operatorCount() const = 0;
  /// "(grasp left can1 gp_can1_left bp_start)"
  virtual std::string operatorName(std::size_t op) const = 0;
  virtual std::vector<PlanParameter>& parameters() = 0;
  virtual const std::vector<PlanParameter>& parameters() const = 0;
  /// The non-fixed parameters operator `op` uses: a motion-planning failure of `op`
  /// resamples one of these (Algorithm 1, line 11).
  virtual std::vector<int> operatorParameters(std::size_t op) const = 0;

  /// Draws a new value for `param` from its sampler (draw) and checks its dimension against
  /// the parameter's bounds (PluginError otherwise), keeps it and checks it for IK
  /// feasibility (feasible). Counts the sample and the check and tells the observer.
  /// Returns whether it is feasible; the value is kept either way.
  bool sample(int param, Rng& rng);
  /// Whether the sampler of `param` can enumerate values (backtracking).
  virtual bool canEnumerate(int param) const = 0;
  virtual std::vector<ParameterValue> enumerate(int param) const = 0;
  /// Sets `param` to `value` and checks it as sample() does (counted the same).
  bool assign(int param, const ParameterValue& value);

  /// Motion plans operator `op` from the state operator op-1 left (op 0: the initial
  /// state) and checks its preconditions (planStep), then counts what that did and tells
  /// the observer of each real planner call.
  StepOutcome motionPlan(std::size_t op);

  RefinementStats& stats() { return stats_; }
  const RefinementStats& stats() const { return stats_; }
  /// Not owned; null for none.
  void setObserver(RefinementObserver* observer) { observer_ = observer; }
  RefinementObserver* observer() const { return observer_; }

 protected:
  /// A value for `param` from its sampler (sample() checks and keeps it).
  virtual ParameterValue draw(int param, Rng& rng) = 0;
  /// Whether the value `param` now holds is feasible (e.g. an arm reaches it); not counted
  /// here: sample() and assign() count it.
  virtual bool feasible(int param) = 0;
  /// Plans operator `op` (see motionPlan). A result whose inputs have not changed may be
  /// returned again, marked reused, without calling the motion planner.
  virtual StepPlanning planStep(std::size_t op) = 0;

 private:
  bool keep(int param, ParameterValue value);

  RefinementStats stats_;
  RefinementObserver* observer_ = nullptr;
};

}  // namespace refinery
