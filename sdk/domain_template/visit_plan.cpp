// A `visit` plan bound to its steps: the refiners' view of it (RefinementProblem), the typed
// steps samplers see, and each step run as IK plus one arm motion from where the last ended.
#include <chrono>
#include <optional>

#include <refinery/error.h>
#include <refinery/robot_model.h>
#include <refinery/robot_state.h>
#include <refinery/scene.h>

#include "visit_domain.h"

namespace visit {

namespace {

constexpr double kCubeHalf = 0.05;      // the touch pose lies in a 10 cm cube ...
constexpr double kAboveTheSpot = 0.10;  // ... centred this far above the spot's centre

class VisitPlan final : public refinery::BoundPlan {
 public:
  VisitPlan(const refinery::DomainProblem& problem, const std::vector<refinery::PlanStep>& plan,
            const refinery::BindContext& context, const VisitArm& arm)
      : BoundPlan(context.samplers),
        initial_(problem.initialState()),
        context_(context),
        arm_(arm),
        ik_rng_(context.rng) {
    const refinery::Scene& scene = *problem.scene();
    for (const auto& step : plan) {
      if (step.action != "touch" || step.arguments.size() != 2)
        throw refinery::Error("plan step " + step.toString() + ": the visit domain only touches");
      const std::string& spot = step.arguments[0];
      refinery::PlanParameter p;
      p.name = step.arguments[1];
      p.type = "touch_pose";
      p.target = spot;
      p.bounds.lower = Eigen::Vector3d::Constant(-kCubeHalf);
      p.bounds.upper = Eigen::Vector3d::Constant(kCubeHalf);
      p.frame = refinery::Pose::Identity();
      p.frame.translation() =
          scene.region(spot).pose.translation() + Eigen::Vector3d(0, 0, kAboveTheSpot);
      params_.push_back(p);
      const int index = static_cast<int>(params_.size() - 1);
      steps_.push_back({step.action, {{spot, "spot", "", -1}, {p.name, "touch_pose", "", index}}});
    }
    results_.resize(steps_.size());
  }

  std::size_t operatorCount() const override { return steps_.size(); }
  std::string operatorName(std::size_t op) const override { return steps_[op].text(); }
  std::vector<refinery::PlanParameter>& parameters() override { return params_; }
  const std::vector<refinery::PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t op) const override {
    return {static_cast<int>(op)};  // step i touches with parameter i
  }

  const std::vector<refinery::PlanStepInfo>& steps() const override { return steps_; }
  refinery::SampleContext sampleContext(int param) const override {
    const refinery::PlanParameter& p = params_[param];
    refinery::SampleContext c;
    c.parameter = p.name;
    c.type = p.type;
    c.target = p.target;
    c.bounds = p.bounds;
    c.frame = p.frame;
    c.scene = &initial_.scene.scene();
    c.state = &initial_.scene;
    c.parameters = &params_;
    c.index = param;
    c.steps = &steps_;
    return c;
  }
  std::vector<refinery::Trajectory> trajectories() const override {
    std::vector<refinery::Trajectory> out;
    for (const auto& r : results_) {
      if (!r.planned || !r.outcome.ok()) break;
      out.push_back(r.trajectory);
    }
    return out;
  }
  const refinery::GeometricState& finalState() const override {
    return results_.empty() || !results_.back().end ? initial_ : *results_.back().end;
  }
  std::vector<std::string> failureFacts(std::size_t /*op*/,
                                        const refinery::StepOutcome& /*outcome*/) const override {
    return {};  // nothing in this domain can be moved out of the way
  }

 protected:
  // Core's sample() and motionPlan() draw from the sampler, count, and tell the observer;
  // the domain only says whether a value is feasible and plans a step.
  bool feasible(int param) override { return solve(param, initial_.robot).has_value(); }
  refinery::StepPlanning planStep(std::size_t op) override;

 private:
  struct Result {
    bool planned = false;
    Eigen::VectorXd input;  // the parameter's value when planned
    Eigen::VectorXd start;  // the arm's values it started from
    refinery::StepOutcome outcome;
    std::optional<refinery::GeometricState> end;  // the state after the step
    refinery::Trajectory trajectory;
  };

  /// The arm's values that put the tool frame at parameter `param`'s value, from `from`.
  std::optional<Eigen::VectorXd> solve(int param, const refinery::RobotState& from) {
    const refinery::PlanParameter& p = params_[param];
    refinery::Pose target = refinery::Pose::Identity();
    target.translation() = p.frame * Eigen::Vector3d(p.value.values);
    const refinery::IkResult result =
        arm_.ik->solve(target, from.positions(), ik_rng_, context_.deadline);
    if (!result.solved()) return std::nullopt;
    refinery::RobotState solved = from;
    solved.setPositions(result.positions);
    return solved.groupPositions(from.model().group(arm_.arm.group));
  }

  refinery::GeometricState initial_;
  refinery::BindContext context_;
  VisitArm arm_;
  refinery::Rng ik_rng_;
  std::vector<refinery::PlanParameter> params_;
  std::vector<refinery::PlanStepInfo> steps_;
  std::vector<Result> results_;
};

refinery::StepPlanning VisitPlan::planStep(std::size_t op) {
  if (op > 0 && !results_[op - 1].end)
    throw refinery::Error("step " + operatorName(op) + " planned before the one before it");
  const refinery::GeometricState start = op == 0 ? initial_ : *results_[op - 1].end;
  const refinery::JointGroup& group = start.robot.model().group(arm_.arm.group);
  const Eigen::VectorXd from = start.robot.groupPositions(group);
  Result& result = results_[op];
  refinery::StepPlanning planned;
  // The same value from the same start: the same motion, no new planner call.
  if (result.planned && result.input == params_[op].value.values && result.start == from) {
    planned.outcome = result.outcome;
    planned.reused = true;
    return planned;
  }
  result = Result{true, params_[op].value.values, from, {}, std::nullopt, {}};
  const auto goal = solve(static_cast<int>(op), start.robot);
  if (!goal) {
    result.outcome.kind = refinery::StepOutcome::Kind::PreconditionViolation;
    result.outcome.violated_parameters = {static_cast<int>(op)};
    result.outcome.predicate = "(ik-feasible " + params_[op].name + ")";
    result.outcome.detail = "no IK solution for the touch from where the arm is";
    planned.outcome = result.outcome;
    return planned;
  }
  context_.world->setRobotState(start.robot);
  const auto t0 = std::chrono::steady_clock::now();
  const refinery::MotionPlanResult motion =
      context_.motion_planner->plan(refinery::MotionRequest{arm_.arm.group, start.robot, *goal},
                                    *context_.world, context_.deadline);
  planned.planner_calls = 1;
  planned.planner_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  planned.collision_checks = motion.states_checked;
  if (!motion.solved()) {
    result.outcome.kind = refinery::StepOutcome::Kind::MotionFailure;
    result.outcome.detail = std::string("arm motion: ") + refinery::toString(motion.status);
    result.outcome.collisions = motion.collisions;
  } else {
    result.end = start;
    result.end->robot.setGroupPositions(group, motion.path.back());
    refinery::Trajectory& t = result.trajectory;
    t.action = steps_[op].text();
    t.phase = "transit";
    t.group = arm_.arm.group;
    for (int v : group.variables) t.joint_names.push_back(start.robot.model().variableNames()[v]);
    t.waypoints = motion.path;
    t.start = std::make_shared<const refinery::GeometricState>(start);
  }
  planned.outcome = result.outcome;
  return planned;
}

}  // namespace

std::unique_ptr<refinery::BoundPlan> bindVisitPlan(const refinery::DomainProblem& problem,
                                                   const std::vector<refinery::PlanStep>& plan,
                                                   const refinery::BindContext& context,
                                                   const VisitArm& arm) {
  return std::make_unique<VisitPlan>(problem, plan, context, arm);
}

}  // namespace visit
