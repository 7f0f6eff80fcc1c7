#pragma once
// The geometric operators of the pick-place interface layer. Each knows its parameters,
// checks one of them for IK feasibility, and motion plans itself from a start state.

#include <memory>
#include <string>
#include <vector>

#include "manipulation/manipulation_plan.h"

namespace refinery {

struct OperatorResult {
  StepOutcome outcome;
  GeometricState end;
  std::vector<Trajectory> trajectories;
  int planner_calls = 0;  ///< MotionPlanner::plan calls made
  double planner_time_s = 0.0;
  /// The work that is no planner call: straight pieces (approach, lift, place, retreat)
  /// checked before a transit, and the collision checks of those pieces and of the planner
  /// calls together (MotionPlanResult::states_checked).
  int straight_checks = 0;
  std::size_t collision_checks = 0;
  /// The step's first motion found its start in collision (MotionStatus::InvalidStart):
  /// the step before left the robot there, so no value of this step's parameters helps.
  bool start_invalid = false;
  /// The step's pose had an IK solution from its base pose (grasp and putdown): what an
  /// out-of-reach fact of the step would deny.
  bool ik_solved = false;
};

class ManipulationPlan::Operator {
 public:
  /// `params` may hold -1 for a parameter the plan does not have (a fixed-base robot's
  /// base pose); it is left out.
  Operator(std::string name, std::vector<int> params) : name_(std::move(name)) {
    for (int p : params)
      if (p >= 0) params_.push_back(p);
  }
  virtual ~Operator();
  const std::string& name() const { return name_; }
  /// Every parameter it uses, fixed ones included.
  const std::vector<int>& params() const { return params_; }
  /// IK feasibility of parameter `param` (one it owns) with the plan's current values,
  /// from the nominal state `initial` (the base moved to the operator's base pose).
  virtual bool feasible(int param, const std::vector<PlanParameter>& values,
                        const GeometricState& initial, ManipulationResources& resources,
                        std::map<std::string, std::string>& attached) = 0;
  virtual OperatorResult apply(const GeometricState& start,
                               const std::vector<PlanParameter>& values,
                               ManipulationResources& resources,
                               std::map<std::string, std::string>& attached) = 0;
  /// The arm it moves (a grasp or putdown), or null (base motion).
  virtual const ArmInfo* arm() const { return nullptr; }
  /// The base pose parameter it acts from (-1: none, a fixed base or a base motion).
  virtual int baseParameter() const { return -1; }
  /// The pose reference and object a failure of this operator is blamed on, for
  /// (obstructs blocker pose object) facts; empty when it has none (base motion).
  virtual std::pair<std::string, std::string> obstructionTarget(
      const std::vector<PlanParameter>&) const {
    return {};
  }

 private:
  std::string name_;
  std::vector<int> params_;
};

struct GraspBinding {
  ArmInfo arm;
  std::string object;
  int grasp = -1;  // parameter indices
  int base = -1;
};

struct PutdownBinding {
  ArmInfo arm;
  std::string object;
  std::string region;   // the region it goes into (putdown), or ""
  std::string support;  // the object it goes onto (stack), or ""
  /// Where the object's frame comes to rest as the plan has it (feasibility checks; the
  /// operator itself puts it onto the support where the support then is).
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  int putdown = -1;
  int grasp = -1;  // the grasp that holds the object (-1 when the plan does not grasp it)
  int base = -1;
};

struct MoveBaseBinding {
  int from = -1;
  int to = -1;
};

std::unique_ptr<ManipulationPlan::Operator> makeGraspOperator(std::string name,
                                                              GraspBinding binding);
std::unique_ptr<ManipulationPlan::Operator> makePutdownOperator(std::string name,
                                                                PutdownBinding binding);
std::unique_ptr<ManipulationPlan::Operator> makeMoveBaseOperator(std::string name,
                                                                 MoveBaseBinding binding);

/// Base pose (x, y, theta) a base parameter stands for: its value relative to its frame,
/// facing the frame's origin; a fixed parameter holds (x, y, theta) directly.
Eigen::Vector3d baseFromParameter(const PlanParameter& parameter);

}  // namespace refinery
