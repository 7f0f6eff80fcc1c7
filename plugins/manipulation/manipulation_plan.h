#pragma once
/// @file
/// The interface layer for pick and place (Srivastava et al. 2014): binds a symbolic plan
/// of the pick-place domain to geometric operators — MoveBase (base motion), Grasp
/// (transit, approach, grasp, attach, lift) and Putdown (transit while carrying, place,
/// detach, retreat) — with typed continuous parameters, and serves them to the refiners
/// through RefinementProblem.
///
/// Which operator each action is comes from the domain (ActionOperators): the pick_place
/// and stack domains share this layer, stack's `stack` being a putdown onto an object.
///
/// Parameters and their coordinates (Chitnis et al. 2016, Sec. VI-A):
///   grasp_pose_<arm>:   the pre-grasp position of the arm's tool frame, relative to the
///                       object's centre, in a 30 cm cube around it. The gripper points
///                       horizontally from there at the object's axis and closes on it at
///                       the pre-grasp height (clamped into the object's height).
///   putdown_pose_<arm>: the pre-place position of the tool frame, relative to the point
///                       where the object's centre comes to rest (centre of the region),
///                       in a 30 cm cube; the object is carried in from there and set down.
///   base_pose:          the base position (x, y) relative to what the robot approaches,
///                       in a 1 m square around it; the base faces it.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manipulation/problem.h"
#include "manipulation/symbols.h"
#include "refinery/arms.h"
#include "refinery/collision_world.h"
#include "refinery/domain.h"
#include "refinery/geometric_state.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/robot_model.h"
#include "refinery/task_planner.h"

namespace refinery {

/// Solves IK for one arm: the arm's variables that put its tip link at `target`, with the
/// other variables as in `state` (seeded from the arm's values there), or nothing.
using ArmIkSolver = std::function<std::optional<Eigen::VectorXd>(
    const RobotState& state, const ArmInfo& arm, const Pose& target, Rng& rng)>;

/// Geometry of the operators (metres).
struct OperatorSettings {
  double lift_height = 0.05;          ///< lift after grasping
  double place_clearance = 0.004;     ///< the object is released this far above its surface
  double min_standoff = 0.02;         ///< pre-grasp at least this far outside the object
  double check_step = 0.02;           ///< rad: collision checks along straight joint segments
  double grasp_height_margin = 0.03;  ///< grasp at least this far inside the object's height
  /// The straight pieces (approach, lift, place, retreat) keep the tool frame on its line:
  /// IK at waypoints this far apart (metres; straight_pieces.h). 0: IK at the piece's end
  /// only, the arm moving on the joint-space line to it (the tool's path may bow).
  double cartesian_step = 0.0;
  /// rad: the most one joint may turn between two waypoints before the piece fails.
  double cartesian_max_jump = 0.3;
  /// The SRDF group_state each arm (by its group) moves to before the base moves (as a PR2
  /// tucks its arms to drive): `tuck_states` for an arm that holds nothing, `carry_states`
  /// for one that holds an object. Empty: the arms stay as they are.
  std::map<std::string, std::string> tuck_states;
  std::map<std::string, std::string> carry_states;
  /// With tuck states: false tucks before every base motion; true (`when: needed`) drives
  /// with the arms as they are and tucks only when that motion fails, as an arm reaching
  /// forward runs into the tower the base drives up to.
  bool tuck_only_when_needed = false;
  /// Top grasps (the domain's `grasps: [side, top]`): a grasp value above the object, not
  /// beside it, grasps it from above, the approach axis pointing down.
  bool top_grasps = false;
  /// The side of the square of base poses around a target (the domain's `base_square`):
  /// the paper's 1 m suits pr2_lite's table edge; a robot whose base must stay farther
  /// from the table to reach over it (the real PR2: about 0.8 m) needs a wider one.
  double base_square = 1.0;
  /// When a grasp's approach or a putdown's place collides with the arm's own links (not
  /// its hand: postureCollision in operators.cpp), IK solutions from this many random
  /// seeds are tried before the step fails (the domain's `posture_retries`).
  int posture_retries = 0;
};

/// The operator a plan's action binds to. A domain names its PDDL's actions and says which
/// operator each one is (ActionOperators); the library knows no domain's action names.
enum class OperatorKind {
  MoveBase,         ///< (ACTION FROM_BASE TO_BASE): the base drives between two base poses
  Grasp,            ///< (ACTION ARM OBJ GRASP_POSE [BASE])
  PutdownInRegion,  ///< (ACTION ARM OBJ PUTDOWN_POSE REGION [BASE]): into a region
  /// (ACTION ARM OBJ PUTDOWN_POSE BELOW [BASE]): onto another object, where the plan has
  /// put that one by then.
  PutdownOnObject,
};
using ActionOperators = std::map<std::string, OperatorKind>;

/// Everything the operators share during one refinement. Not owned.
struct ManipulationResources {
  std::shared_ptr<const RobotModel> robot;
  std::vector<ArmInfo> arms;
  CollisionWorld* world = nullptr;
  /// What `world` has attached now (object -> link), shared by every refinement that uses it.
  std::shared_ptr<std::map<std::string, std::string>> world_attachments =
      std::make_shared<std::map<std::string, std::string>>();
  MotionPlanner* motion_planner = nullptr;
  /// Sampler for each parameter type (resolved from the config's `samplers:`).
  std::map<std::string, ParameterSampler*> samplers;
  ArmIkSolver ik;
  OperatorSettings settings;
  /// What each action of the domain's plans is (the domain's table).
  ActionOperators actions;
  Deadline deadline = Deadline::never();
  Rng rng{1};  ///< for IK restarts (the refiner's Rng draws the samples)
};

class ManipulationPlan final : public BoundPlan {
 public:
  /// Binds `plan` to operators, by resources.actions. Throws Error
  /// for an action the layer does not know.
  ManipulationPlan(const ManipulationProblem& problem, const std::vector<PlanStep>& plan,
                   const GeometricState& initial, const ManipulationResources& resources);
  ~ManipulationPlan() override;

  std::size_t operatorCount() const override;
  std::string operatorName(std::size_t op) const override;
  std::vector<PlanParameter>& parameters() override { return params_; }
  const std::vector<PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t op) const override;

  const std::vector<PlanStepInfo>& steps() const override { return steps_; }
  /// The sample context of a parameter (bounds, frame, scene), as its sampler sees it.
  SampleContext sampleContext(int param) const override;
  /// The trajectories of the operators planned so far, in order (valid after a success).
  std::vector<Trajectory> trajectories() const override;
  /// The state after the last operator (valid after a success).
  const GeometricState& finalState() const override;
  /// The symbolic facts a failure of operator `op` means, e.g.
  /// "(obstructs can2 gp_can1_left can1)" for every movable object in its collision report
  /// other than the one the operator handles, or "(out-of-reach pd_target_left bp_start)"
  /// when its pose had no IK solution from its base pose.
  std::vector<std::string> failureFacts(std::size_t op, const StepOutcome& outcome) const override;

  class Operator;

 protected:
  /// Whether the first operator that uses `param` finds its value feasible (IK).
  bool feasible(int param) override;
  /// Applies operator `op` from where the previous one left the robot (the idle arm moved
  /// out of the way first when it blocks); the same inputs give the cached result.
  StepPlanning planStep(std::size_t op) override;

 private:
  int parameterIndex(const std::string& symbol, const std::string& type, const std::string& role,
                     const std::string& target, const Bounds& bounds, const Pose& frame);
  /// The base pose parameter `symbol` (bp_start, or bp_<target> centred on the target: on
  /// an object where the plan has put it by then, `planned_rest`).
  int baseParameter(const std::string& symbol,
                    const std::map<std::string, Eigen::Vector3d>& planned_rest);
  /// What binding the steps so far has learned: the grasp parameter of each held
  /// "arm/object", and where each object the plan puts down comes to rest.
  struct BindingMemo {
    std::map<std::string, int> last_grasp;
    std::map<std::string, Eigen::Vector3d> planned_rest;
  };
  void bindStep(const PlanStep& step, BindingMemo& memo);
  void bindMoveBase(const PlanStep& step, BindingMemo& memo, PlanStepInfo& info);
  void bindGrasp(const PlanStep& step, BindingMemo& memo, PlanStepInfo& info);
  void bindPutdown(const PlanStep& step, bool onto_object, BindingMemo& memo, PlanStepInfo& info);
  const GeometricState& startStateOf(std::size_t op) const;
  /// How many operators handle pose reference `pose` from base parameter `base`.
  std::size_t usesOfPose(const std::string& pose, int base) const;

  const ManipulationProblem& problem_;
  GeometricState initial_;
  ManipulationResources resources_;  ///< a copy: its IK Rng is this refinement's own
  std::vector<PlanParameter> params_;
  std::vector<std::unique_ptr<Operator>> ops_;
  std::vector<PlanStepInfo> steps_;  ///< the plan as samplers see it
  std::vector<int> owner_;           ///< the operator that checks a parameter's feasibility
  struct Cached;
  std::vector<std::unique_ptr<Cached>> cache_;
  std::uint64_t next_serial_ = 0;  ///< numbers each planned result (0: the initial state)
  /// Per operator: its pose had an IK solution from its base pose in some attempt of this
  /// refinement (failureFacts then raises no out-of-reach fact for it).
  std::vector<bool> ik_solved_;
};

}  // namespace refinery
