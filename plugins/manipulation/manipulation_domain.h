#pragma once
/// @file
/// The pick-place domain plugin (`domain: {plugin: pick_place}`): the paper's interface
/// layer as a Domain. It reads problems (the paper's scenarios or a scene file with a goal
/// of one or several placements), decides what the robot reaches from where (reach.h),
/// writes the PDDL, binds plans to the MoveBase, Grasp and Putdown operators and raises
/// failures as (obstructs ...) facts. The stack domain derives from it.
///
/// Settings: `pddl:` a PDDL domain file to use instead of the built-in one (for variants of
/// the domain with the same actions), relative to the config's folder.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "manipulation/manipulation_plan.h"
#include "manipulation/problem.h"
#include "manipulation/robot_start.h"
#include "refinery/arms.h"
#include "refinery/config.h"
#include "refinery/domain.h"
#include "refinery/inverse_kinematics.h"
#include "refinery/plugin_context.h"

namespace refinery {

/// The IK options of the operators' feasibility checks for `arm`: a few restarts (most
/// infeasible samples fail fast) and tolerances a grasp forgives.
IkOptions feasibilityIkOptions(const ArmInfo& arm);

/// The state a problem starts in: the robot as the scene's robot section sets it.
GeometricState initialState(const ManipulationProblem& problem,
                            const std::shared_ptr<const RobotModel>& robot);

/// A pick-place problem as the pipeline holds it.
class ManipulationTask : public DomainProblem {
 public:
  ManipulationTask(ManipulationProblem problem, std::shared_ptr<const RobotModel> robot,
                   std::vector<ArmInfo> arms);
  std::string description() const override { return problem_.description; }
  std::shared_ptr<const Scene> scene() const override { return problem_.scene; }
  GeometricState initialState() const override;
  pddl::Problem pddlProblem() const override;
  void restoreNames(std::vector<PlanStep>& plan) const override;
  std::vector<std::string> explainNoPlan(const std::vector<std::string>& unreachable_goals,
                                         const std::vector<std::string>& facts) const override;

  const ManipulationProblem& problem() const { return problem_; }

 protected:
  /// The goal's atoms, each with the objects and regions it involves: ("(at cup mat)",
  /// {cup, mat}).
  virtual std::vector<std::pair<std::string, std::vector<std::string>>> goalAtoms() const;

  ManipulationProblem problem_;
  std::shared_ptr<const RobotModel> robot_;
  std::vector<ArmInfo> arms_;
  std::map<std::string, std::string> spellings_;  ///< lower case -> as written (symbols.h)
};

/// A domain's built-in PDDL: one for a robot with a base group, one without base poses for
/// a fixed-base robot (their problems differ the same way, symbols.h).
struct BuiltinPddl {
  const char* mobile;
  const char* mobile_name;
  const char* fixed_base;
  const char* fixed_base_name;
};

class ManipulationDomain : public Domain {
 public:
  /// `settings` is the config's `domain:` mapping; a `pddl:` file there replaces `builtin`
  /// whatever the robot. Throws ConfigError/ModelError.
  ManipulationDomain(const YAML::Node& settings, const PluginContext& context,
                     const BuiltinPddl& builtin, ActionOperators actions);

  std::string pddlDomain() const override { return pddl_text_; }
  std::string pddlSource() const override { return pddl_source_; }
  std::vector<ParameterTypeInfo> parameterTypes() const override;
  std::vector<std::string> planRoles() const override;
  std::unique_ptr<DomainProblem> makeProblem(const ProblemSource& source,
                                             CollisionWorld& world) const override;
  void syncToStart(const DomainProblem& problem, CollisionWorld& world) const override;
  std::unique_ptr<BoundPlan> bind(const DomainProblem& problem, const std::vector<PlanStep>& plan,
                                  const BindContext& context) const override;
  TrajectoryValidation validate(const DomainProblem& problem,
                                const std::vector<Trajectory>& trajectories,
                                CollisionWorld& world) const override;

  const std::vector<ArmInfo>& arms() const { return arms_; }
  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  /// The resources the operators of a plan on `context`'s world use.
  ManipulationResources resourcesFor(const BindContext& context) const;

 protected:
  /// Decides what the robot reaches in `problem` (reach.h), with `world` (empty) filled
  /// with its scene; a goal out of reach from anywhere is a ConfigError at `source`.
  void decideReachOf(ManipulationProblem& problem, const ProblemSource& source,
                     CollisionWorld& world) const;
  const ManipulationProblem& problemOf(const DomainProblem& problem) const;
  /// The robot the scenario generators start (robot_start.h): the model and the arms found.
  GeneratorRobot generatorRobot() const { return {robot_, arms_}; }
  /// `base_motion_arms: {free: STATE, holding: STATE}`: the SRDF group_states of every arm
  /// for base motion (OperatorSettings::tuck_states, carry_states); each STATE is one name
  /// for all arms or a mapping {ARM_GROUP: NAME} that covers every arm.
  void readBaseMotionArms(ConfigReader& reader);
  std::map<std::string, std::string> readArmStates(ConfigReader& arms,
                                                   const std::string& key) const;
  /// `arms: {ARM: {tool_frame: LINK, approach_axis: +z}}`: what findArms inferred, overridden.
  void readArmOverrides(ConfigReader& reader);
  /// `grasps: [side, top]` (default [side]): OperatorSettings::top_grasps.
  void readGrasps(ConfigReader& reader);

  std::shared_ptr<const RobotModel> robot_;
  std::vector<ArmInfo> arms_;
  std::map<std::string, IkSolver> ik_;        ///< by arm group
  std::map<std::string, IkSolver> reach_ik_;  ///< the same with more restarts (reach.h)
  std::string pddl_text_;
  std::string pddl_source_;
  OperatorSettings operator_settings_;
  ActionOperators actions_;  ///< which operator each action of the domain's PDDL is
};

}  // namespace refinery
