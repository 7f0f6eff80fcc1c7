#pragma once
// The `visit` domain, a template for domain plugins: the robot's first arm must touch every
// spot (a region of the scene) with its tool frame, in any order. One continuous parameter
// per spot, of type `touch_pose`: where the tool frame goes, in a 10 cm cube 10 cm above the
// spot's centre. Each plan step is an IK solution and an arm motion. Small on purpose: it
// shows every part of refinery::Domain with nothing but the installed SDK.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <refinery/arms.h>
#include <refinery/domain.h>
#include <refinery/inverse_kinematics.h>
#include <refinery/plugin_context.h>

namespace visit {

/// A problem: a scene and the spots to touch.
class VisitProblem final : public refinery::DomainProblem {
 public:
  VisitProblem(std::shared_ptr<const refinery::Scene> scene, std::vector<std::string> spots,
               std::shared_ptr<const refinery::RobotModel> robot);
  std::string description() const override;
  std::shared_ptr<const refinery::Scene> scene() const override { return scene_; }
  refinery::GeometricState initialState() const override;
  refinery::pddl::Problem pddlProblem() const override;

 private:
  std::shared_ptr<const refinery::Scene> scene_;
  std::vector<std::string> spots_;
  std::shared_ptr<const refinery::RobotModel> robot_;
};

/// What a bound plan shares with the domain that made it.
struct VisitArm {
  refinery::ArmInfo arm;
  const refinery::IkSolver* ik = nullptr;
};

/// A plan bound to its steps (visit_plan.cpp).
std::unique_ptr<refinery::BoundPlan> bindVisitPlan(const refinery::DomainProblem& problem,
                                                   const std::vector<refinery::PlanStep>& plan,
                                                   const refinery::BindContext& context,
                                                   const VisitArm& arm);

class VisitDomain final : public refinery::Domain {
 public:
  VisitDomain(const YAML::Node& settings, const refinery::PluginContext& context);
  std::string pddlDomain() const override;
  std::string pddlSource() const override { return "visit.pddl (in visit_domain.cpp)"; }
  std::vector<refinery::ParameterTypeInfo> parameterTypes() const override;
  std::vector<std::string> planRoles() const override { return {}; }
  std::unique_ptr<refinery::DomainProblem> makeProblem(
      const refinery::ProblemSource& source, refinery::CollisionWorld& world) const override;
  void syncToStart(const refinery::DomainProblem& problem,
                   refinery::CollisionWorld& world) const override;
  std::unique_ptr<refinery::BoundPlan> bind(const refinery::DomainProblem& problem,
                                            const std::vector<refinery::PlanStep>& plan,
                                            const refinery::BindContext& context) const override;
  refinery::TrajectoryValidation validate(const refinery::DomainProblem& problem,
                                          const std::vector<refinery::Trajectory>& trajectories,
                                          refinery::CollisionWorld& world) const override;

 private:
  std::shared_ptr<const refinery::RobotModel> robot_;
  refinery::ArmInfo arm_;
  std::unique_ptr<refinery::IkSolver> ik_;
};

}  // namespace visit
