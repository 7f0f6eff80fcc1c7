// The `visit` domain: its PDDL, problems, the checks of its trajectories, and its factory.
#include "visit_domain.h"

#include <cmath>

#include <refinery/config.h>
#include <refinery/error.h>
#include <refinery/pddl/problem_builder.h>
#include <refinery/robot_model.h>
#include <refinery/robot_state.h>
#include <refinery/scene.h>
#include <refinery/sdk/register.h>

namespace visit {

namespace {

const char* const kPddl = R"PDDL(
(define (domain visit)
  (:requirements :strips :typing)
  (:types spot touch_pose)
  (:predicates (visited ?s - spot) (touch-of ?p - touch_pose ?s - spot))
  (:action touch
    :parameters (?s - spot ?p - touch_pose)
    :precondition (touch-of ?p ?s)
    :effect (visited ?s)))
)PDDL";

}  // namespace

VisitProblem::VisitProblem(std::shared_ptr<const refinery::Scene> scene,
                           std::vector<std::string> spots,
                           std::shared_ptr<const refinery::RobotModel> robot)
    : scene_(std::move(scene)), spots_(std::move(spots)), robot_(std::move(robot)) {}

std::string VisitProblem::description() const {
  return "touch " + std::to_string(spots_.size()) + " spot(s) of " +
         scene_->sourceFile().filename().string();
}

refinery::GeometricState VisitProblem::initialState() const {
  refinery::RobotState robot(robot_);
  scene_->applyRobotInit(robot);
  return refinery::GeometricState{robot, refinery::SceneState(scene_)};
}

refinery::pddl::Problem VisitProblem::pddlProblem() const {
  // A tree, not text: the pipeline checks it against visit.pddl and adds learned facts.
  refinery::pddl::ProblemBuilder out("visit", "visit", "generated visit problem");
  std::vector<std::string> touches;
  for (const auto& spot : spots_) touches.push_back("tp_" + spot);
  out.objects(spots_, "spot").objects(touches, "touch_pose");
  for (const auto& spot : spots_) out.fact("touch-of", {"tp_" + spot, spot});
  for (const auto& spot : spots_) out.goal("visited", {spot});
  return out.problem();
}

VisitDomain::VisitDomain(const YAML::Node& settings, const refinery::PluginContext& context)
    : robot_(context.robot) {
  refinery::ConfigReader reader(settings, context.config_file, context.key_path);
  reader.allow("plugin");
  reader.finish();  // this domain has no settings: any other key is an error
  if (!robot_) throw refinery::ConfigError(context.key_path + ": the visit domain needs a robot");
  arm_ = refinery::findArms(*robot_).front();
  refinery::IkOptions options;
  options.tip_link = arm_.tip_link;
  options.orientation = false;  // a touch: only where the tool frame is counts
  options.position_tolerance = 1e-3;
  options.max_attempts = 10;
  ik_ = std::make_unique<refinery::IkSolver>(robot_, arm_.group, options);
}

std::string VisitDomain::pddlDomain() const {
  return kPddl;
}

std::vector<refinery::ParameterTypeInfo> VisitDomain::parameterTypes() const {
  // What a value means, for samplers and pictures: no role of plan_steps.h fits a touch.
  return {{"touch_pose",
           "",
           "",
           "origin 10 cm above the spot's centre, world axes; the tool frame's position",
           {"x (m)", "y (m)", "z (m)"}}};
}

std::unique_ptr<refinery::DomainProblem> VisitDomain::makeProblem(
    const refinery::ProblemSource& source, refinery::CollisionWorld& /*world*/) const {
  refinery::ConfigReader reader(source.settings, source.config_file, "problem");
  const auto scene = refinery::Scene::load(reader.getPath("scene", source.config_dir, true));
  std::vector<std::string> spots = reader.get<std::vector<std::string>>("spots", {});
  reader.finish();
  if (spots.empty()) {
    for (const auto& region : scene->regions()) spots.push_back(region.name);
  }
  for (const auto& spot : spots) {
    if (scene->findRegion(spot) == nullptr)
      reader.failAt("spots", "'" + spot + "' is not a region of the scene");
  }
  if (spots.empty()) reader.failAt("scene", "the scene has no region to touch");
  return std::make_unique<VisitProblem>(scene, spots, robot_);
}

void VisitDomain::syncToStart(const refinery::DomainProblem& problem,
                              refinery::CollisionWorld& world) const {
  world.setRobotState(problem.initialState().robot);
}

std::unique_ptr<refinery::BoundPlan> VisitDomain::bind(const refinery::DomainProblem& problem,
                                                       const std::vector<refinery::PlanStep>& plan,
                                                       const refinery::BindContext& context) const {
  return bindVisitPlan(problem, plan, context, VisitArm{arm_, ik_.get()});
}

refinery::TrajectoryValidation VisitDomain::validate(
    const refinery::DomainProblem& /*problem*/,
    const std::vector<refinery::Trajectory>& trajectories, refinery::CollisionWorld& world) const {
  refinery::TrajectoryValidation out;
  for (const auto& t : trajectories) {
    refinery::RobotState state = t.start->robot;
    const refinery::JointGroup& group = state.model().group(t.group);
    for (std::size_t i = 0; i + 1 < t.waypoints.size(); ++i) {
      const Eigen::VectorXd& a = t.waypoints[i];
      const Eigen::VectorXd& b = t.waypoints[i + 1];
      const int steps =
          std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / 0.01)));
      for (int k = 0; k <= steps; ++k) {
        state.setGroupPositions(group, a + (b - a) * (static_cast<double>(k) / steps));
        world.setRobotState(state);
        ++out.states_checked;
        refinery::CollisionReport report;
        if (world.inCollision(&report)) {
          out.valid = false;
          out.first_failure = t.action + " segment " + std::to_string(i);
          for (const auto& c : report.contacts)
            out.first_failure += " " + c.body_a + " ~ " + c.body_b;
          return out;
        }
      }
    }
  }
  return out;
}

namespace {

class VisitDomainFactory final : public refinery::DomainFactory {
 public:
  std::string description() const override {
    return "touch every spot of a scene with the tool frame (the SDK's domain template)";
  }
  std::unique_ptr<refinery::Domain> create(const std::string& /*name*/, const YAML::Node& config,
                                           const refinery::PluginContext& context) const override {
    return std::make_unique<VisitDomain>(config, context);
  }
};

}  // namespace
}  // namespace visit

using visit::VisitDomainFactory;
REFINERY_REGISTER_DOMAIN(VisitDomainFactory, "visit")
