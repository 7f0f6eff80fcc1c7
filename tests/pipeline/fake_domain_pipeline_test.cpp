// The Pipeline's loop (plan -> bind -> refine -> facts -> replan) driven by a fake domain,
// with no geometry of its own: a robot must pass one of a few doors; a door's step fails in
// the first N plans that use it (N from the problem), and its failure is the fact
// (blocked DOOR). What is tested is the loop, not a domain: replanning around a failure,
// forgetting the facts when together they leave no plan, the replan bound and the deadline.
// The robot, collision world, task planner and sampler are the build tree's real plugins.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plugin_support.h"
#include "refinery/config.h"
#include "refinery/domain.h"
#include "refinery/error.h"
#include "refinery/pddl/problem_builder.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/run_config.h"
#include "refinery/scene.h"
#include "robot/temp_files.h"

namespace refinery {
namespace {

const char* const kDoorsPddl = R"PDDL(
(define (domain doors)
  (:requirements :strips :typing :negative-preconditions)
  (:types door knob)
  (:predicates (passed) (knob-of ?k - knob ?d - door) (blocked ?d - door))
  (:action pass
    :parameters (?d - door ?k - knob)
    :precondition (and (knob-of ?k ?d) (not (blocked ?d)))
    :effect (passed)))
)PDDL";

/// The doors, in order, and how many plans each still fails in (shared by its plans).
class DoorsProblem final : public DomainProblem {
 public:
  DoorsProblem(std::shared_ptr<const Scene> scene, std::shared_ptr<const RobotModel> robot,
               std::vector<std::string> doors, std::map<std::string, int> fails,
               std::set<std::string> silent)
      : scene_(std::move(scene)),
        robot_(std::move(robot)),
        doors_(std::move(doors)),
        fails_left_(std::move(fails)),
        silent_(std::move(silent)) {}

  std::string description() const override { return "doors"; }
  std::shared_ptr<const Scene> scene() const override { return scene_; }
  GeometricState initialState() const override {
    RobotState robot(robot_);
    scene_->applyRobotInit(robot);
    return GeometricState{robot, SceneState(scene_)};
  }
  pddl::Problem pddlProblem() const override {
    pddl::ProblemBuilder out("doors", "doors", "doors problem");
    std::vector<std::string> knobs;
    for (const auto& door : doors_) knobs.push_back("k_" + door);
    out.objects(doors_, "door").objects(knobs, "knob");
    for (const auto& door : doors_) out.fact("knob-of", {"k_" + door, door});
    out.goal("passed", {});
    return out.problem();
  }
  /// True when a plan bound now fails at `door` (and one failure fewer is left).
  bool takeFailure(const std::string& door) const {
    int& left = fails_left_[door];
    if (left <= 0) return false;
    --left;
    return true;
  }
  /// Whether `door`'s failures raise no fact (the domain cannot say why it is stuck).
  bool silent(const std::string& door) const { return silent_.count(door) > 0; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const RobotModel> robot_;
  std::vector<std::string> doors_;
  mutable std::map<std::string, int> fails_left_;
  std::set<std::string> silent_;
};

/// One step per plan step, one 1-D knob parameter per step; a failing door fails every
/// motion plan of its step.
class DoorsPlan final : public BoundPlan {
 public:
  DoorsPlan(const DoorsProblem& problem, const std::vector<PlanStep>& plan,
            const BindContext& context, std::string fact_predicate)
      : BoundPlan(context.samplers),
        initial_(problem.initialState()),
        fact_predicate_(std::move(fact_predicate)) {
    for (const auto& step : plan) {
      PlanParameter p;
      p.name = step.arguments.at(1);
      p.type = "knob";
      p.target = step.arguments.at(0);
      p.bounds.lower = Eigen::VectorXd::Zero(1);
      p.bounds.upper = Eigen::VectorXd::Ones(1);
      p.frame = Pose::Identity();
      params_.push_back(p);
      doors_.push_back(step.arguments.at(0));
      failing_.push_back(problem.takeFailure(step.arguments.at(0)));
      silent_.push_back(problem.silent(step.arguments.at(0)));
      steps_.push_back({step.action, {{p.target, "door", "", -1}, {p.name, "knob", "", 0}}});
    }
  }

  std::size_t operatorCount() const override { return steps_.size(); }
  std::string operatorName(std::size_t op) const override { return "(pass " + doors_[op] + ")"; }
  std::vector<PlanParameter>& parameters() override { return params_; }
  const std::vector<PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t op) const override {
    return {static_cast<int>(op)};
  }
  const std::vector<PlanStepInfo>& steps() const override { return steps_; }
  SampleContext sampleContext(int param) const override {
    SampleContext c;
    c.parameter = params_[param].name;
    c.type = "knob";
    c.target = params_[param].target;
    c.bounds = params_[param].bounds;
    c.frame = params_[param].frame;
    c.scene = &initial_.scene.scene();
    c.state = &initial_.scene;
    c.parameters = &params_;
    c.index = param;
    c.steps = &steps_;
    return c;
  }
  std::vector<Trajectory> trajectories() const override { return {}; }
  const GeometricState& finalState() const override { return initial_; }
  std::vector<std::string> failureFacts(std::size_t op, const StepOutcome&) const override {
    if (silent_[op]) return {};
    return {"(" + fact_predicate_ + " " + doors_[op] + ")"};
  }

 protected:
  bool feasible(int) override { return true; }
  StepPlanning planStep(std::size_t op) override {
    StepPlanning planned;
    planned.planner_calls = 1;
    if (failing_[op]) {
      planned.outcome.kind = StepOutcome::Kind::MotionFailure;
      planned.outcome.detail = doors_[op] + " is stuck";
    }
    return planned;
  }

 private:
  GeometricState initial_;
  std::string fact_predicate_;
  std::vector<PlanParameter> params_;
  std::vector<std::string> doors_;
  std::vector<bool> failing_;
  std::vector<bool> silent_;
  std::vector<PlanStepInfo> steps_;
};

/// problem: {scene: FILE, doors: [{name: door1, fails: 1}, ...]}
class DoorsDomain final : public Domain {
 public:
  /// `knob_role`: the role the domain declares for its knob type (its parameters have none);
  /// `wall_at_start`: the start state has a wall through the robot's base;
  /// `fact_predicate`: the predicate of its failure facts ("blocked", which its PDDL declares).
  DoorsDomain(std::shared_ptr<const RobotModel> robot, std::string knob_role, bool wall_at_start,
              std::string fact_predicate)
      : robot_(std::move(robot)),
        knob_role_(std::move(knob_role)),
        wall_at_start_(wall_at_start),
        fact_predicate_(std::move(fact_predicate)) {}
  std::string pddlDomain() const override { return kDoorsPddl; }
  std::string pddlSource() const override { return "doors.pddl"; }
  std::vector<ParameterTypeInfo> parameterTypes() const override {
    return {{"knob", "", knob_role_, "the door's knob, turned", {"turn (0 to 1)"}}};
  }
  std::vector<std::string> planRoles() const override { return {}; }
  std::unique_ptr<DomainProblem> makeProblem(const ProblemSource& source,
                                             CollisionWorld&) const override {
    ConfigReader reader(source.settings, source.config_file, "problem");
    const auto scene = Scene::load(reader.getPath("scene", source.config_dir, true));
    std::vector<std::string> doors;
    std::map<std::string, int> fails;
    std::set<std::string> silent;
    for (const auto& door : source.settings["doors"]) {
      doors.push_back(door["name"].as<std::string>());
      fails[doors.back()] = door["fails"].as<int>();
      if (door["silent"].as<bool>(false)) silent.insert(doors.back());
    }
    reader.allow("doors");
    reader.finish();
    return std::make_unique<DoorsProblem>(scene, robot_, doors, fails, silent);
  }
  void syncToStart(const DomainProblem& problem, CollisionWorld& world) const override {
    world.setRobotState(problem.initialState().robot);
    if (wall_at_start_ && !world.hasObject("wall")) {
      Pose at = Pose::Identity();
      at.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
      world.addObject("wall", {PlacedShape{Shape::box(0.1, 2.0, 0.6), Pose::Identity()}}, at);
    }
  }
  std::unique_ptr<BoundPlan> bind(const DomainProblem& problem, const std::vector<PlanStep>& plan,
                                  const BindContext& context) const override {
    return std::make_unique<DoorsPlan>(dynamic_cast<const DoorsProblem&>(problem), plan, context,
                                       fact_predicate_);
  }
  TrajectoryValidation validate(const DomainProblem&, const std::vector<Trajectory>&,
                                CollisionWorld&) const override {
    return {};
  }

 private:
  std::shared_ptr<const RobotModel> robot_;
  std::string knob_role_;
  bool wall_at_start_ = false;
  std::string fact_predicate_;
};

class DoorsFactory final : public DomainFactory {
 public:
  std::unique_ptr<Domain> create(const std::string&, const YAML::Node& settings,
                                 const PluginContext& context) const override {
    return std::make_unique<DoorsDomain>(context.robot, settings["knob_role"].as<std::string>(""),
                                         settings["wall_at_start"].as<bool>(false),
                                         settings["fact"].as<std::string>("blocked"));
  }
};

class FakeDomainPipeline : public ::testing::Test {
 protected:
  /// Runs the doors problem `doors` ("[{name: door1, fails: 1}, ...]") once.
  RunOutcome run(const std::string& doors, int max_replans = 5,
                 Deadline deadline = Deadline::in(30.0),
                 const std::string& samplers = "{knob: {plugin: uniform}}",
                 const std::string& domain = "{plugin: test_doors}") {
    const std::string source = REFINERY_SOURCE_DIR;
    const auto file = dir_.path() / "doors.yaml";
    std::ofstream(file) << "robot: " << source << "/examples/models/pr2_lite/pr2_lite.urdf\n"
                        << "domain: " << domain << "\n"
                        << "problem: {scene: " << source << "/examples/scenes/three_blocks.yaml"
                        << ", doors: " << doors << "}\n"
                        << "seed: 1\n"
                        << "plugins:\n"
                        << "  task_planner: {plugin: ff}\n"
                        << "  collision_world: {plugin: bullet}\n"
                        << "  samplers: " << samplers << "\n"
                        << "refinement: {algorithm: randomized, " << refinement_
                        << ", max_replans: " << max_replans << ", time_limit: 30}\n";
    PluginLoader loader(test::buildTreePlugins());
    loader.addFactory(PluginInterface::Domain, "test_doors", std::make_shared<DoorsFactory>(),
                      "fake_domain_pipeline_test");
    const RunConfig config = RunConfig::load(file);
    Pipeline pipeline(config, loader);
    const std::unique_ptr<DomainProblem> problem = pipeline.problem(1);
    return pipeline.run(*problem, 1, deadline);
  }

  static std::string planText(const RunOutcome& outcome) {
    std::string text;
    for (const auto& step : outcome.plan) text += step.toString();
    return text;
  }

  test::TempDir dir_;
  std::string refinement_ = "max_iterations: 3";  // the refinement's other keys
};

TEST_F(FakeDomainPipeline, SolvesAtOnceWhenNothingFails) {
  const RunOutcome outcome = run("[{name: door1, fails: 0}, {name: door2, fails: 0}]");
  ASSERT_TRUE(outcome.solved) << outcome.message;
  EXPECT_EQ(outcome.status, RunStatus::Solved);
  EXPECT_EQ(outcome.task_plans, 1);
  EXPECT_TRUE(outcome.facts.empty());
  EXPECT_EQ(outcome.final_refinement.mp_calls, 1);
}

TEST_F(FakeDomainPipeline, ReplansAroundTheFactOfAFailure) {
  const RunOutcome outcome = run("[{name: door1, fails: 9}, {name: door2, fails: 0}]");
  ASSERT_TRUE(outcome.solved) << outcome.message;
  EXPECT_EQ(outcome.task_plans, 2);
  EXPECT_EQ(outcome.facts, std::vector<std::string>{"(blocked door1)"});
  EXPECT_EQ(planText(outcome), "(pass door2 k_door2)");
  EXPECT_EQ(outcome.fact_resets, 0);
  // Three iterations on door1 (each a failed motion plan), one on door2.
  EXPECT_EQ(outcome.all_refinements.mp_calls, 4);
  EXPECT_EQ(outcome.final_refinement.mp_calls, 1);
}

TEST_F(FakeDomainPipeline, ReturnsToTheTaskPlannerWhenTheSameFactRepeats) {
  refinement_ = "max_iterations: 50, return_after_repeats: 2";
  const RunOutcome outcome = run("[{name: door1, fails: 9}, {name: door2, fails: 0}]");
  ASSERT_TRUE(outcome.solved) << outcome.message;
  EXPECT_EQ(outcome.facts, std::vector<std::string>{"(blocked door1)"});
  // Two failures on door1 that both say (blocked door1), then door2: not 50 + 1.
  EXPECT_EQ(outcome.all_refinements.mp_calls, 3);
  refinement_ = "max_iterations: 50";
  EXPECT_EQ(run("[{name: door1, fails: 9}, {name: door2, fails: 0}]").all_refinements.mp_calls, 51);
}

TEST_F(FakeDomainPipeline, ForgetsTheFactsWhenTogetherTheyLeaveNoPlan) {
  // door1 fails once, door2 once: with both blocked there is no plan, so the facts are
  // forgotten and the plan through door1 refined again, which now works.
  const RunOutcome outcome = run("[{name: door1, fails: 1}, {name: door2, fails: 1}]");
  ASSERT_TRUE(outcome.solved) << outcome.message;
  EXPECT_EQ(outcome.fact_resets, 1);
  EXPECT_EQ(outcome.task_plans, 4);  // door1, door2, none (reset), door1
  EXPECT_EQ(planText(outcome), "(pass door1 k_door1)");
  EXPECT_EQ(outcome.facts, (std::vector<std::string>{"(blocked door1)", "(blocked door2)"}));
}

TEST_F(FakeDomainPipeline, ForgetsTheFactsAfterRefinementsInARowThatRaiseNone) {
  // door1 fails once and says so; door2 then fails in every plan without saying why. Its
  // plan, refined again and again, would spend every replan; after forget_facts_after of
  // them the facts are forgotten and door1, which works now, is taken.
  const std::string doors = "[{name: door1, fails: 1}, {name: door2, fails: 99, silent: true}]";
  refinement_ = "max_iterations: 3, forget_facts_after: 2";
  const RunOutcome outcome = run(doors, 8);
  ASSERT_TRUE(outcome.solved) << outcome.message;
  EXPECT_EQ(outcome.fact_resets, 1);
  EXPECT_EQ(planText(outcome), "(pass door1 k_door1)");
  // door1 (raises its fact), door2, door2 again (the facts forgotten after it), door1.
  ASSERT_EQ(outcome.history.size(), 4u);
  EXPECT_FALSE(outcome.history[1].facts_forgotten);
  EXPECT_TRUE(outcome.history[2].reused);
  EXPECT_TRUE(outcome.history[2].facts_forgotten);
  EXPECT_EQ(outcome.history[3].facts_given, 0u);
  // 0: kept until they leave no plan, which they never do here.
  refinement_ = "max_iterations: 3, forget_facts_after: 0";
  const RunOutcome kept = run(doors, 8);
  EXPECT_FALSE(kept.solved);
  EXPECT_EQ(kept.fact_resets, 0);
  EXPECT_EQ(kept.task_plans, 9);
}

TEST_F(FakeDomainPipeline, KeepsAHistoryOfEveryPlanAndWhatItsFailureRaised) {
  const RunOutcome outcome = run("[{name: door1, fails: 1}, {name: door2, fails: 1}]");
  ASSERT_TRUE(outcome.solved) << outcome.message;
  ASSERT_EQ(outcome.history.size(), static_cast<std::size_t>(outcome.task_plans));
  // door1 (fails, raises its fact), door2 (the same), no plan (reset), door1 again.
  const auto& h = outcome.history;
  EXPECT_EQ(h[0].facts_given, 0U);
  EXPECT_EQ(h[0].raised, std::vector<std::string>{"(blocked door1)"});
  EXPECT_NE(h[0].failed_step.find("door1"), std::string::npos) << h[0].failed_step;
  EXPECT_EQ(h[1].facts_given, 1U);
  EXPECT_EQ(h[1].raised, std::vector<std::string>{"(blocked door2)"});
  EXPECT_TRUE(h[2].fact_reset);
  EXPECT_EQ(h[2].facts_given, 2U);
  EXPECT_TRUE(h[3].reused);  // the plan made without facts, refined again
  EXPECT_TRUE(h[3].failed_step.empty());
  EXPECT_EQ(h[3].plan_length, outcome.plan.size());
  std::size_t mp_calls = 0;
  for (const auto& record : h) mp_calls += record.refinement.mp_calls;
  EXPECT_EQ(mp_calls, outcome.all_refinements.mp_calls);
}

TEST_F(FakeDomainPipeline, StopsAfterMaxReplans) {
  const RunOutcome outcome = run("[{name: door1, fails: 99}, {name: door2, fails: 99}]", 4);
  EXPECT_FALSE(outcome.solved);
  EXPECT_EQ(outcome.status, RunStatus::RefinementFailed) << outcome.message;
  EXPECT_EQ(outcome.task_plans, 5);  // the first plan and 4 replans, one of them a reset
  EXPECT_EQ(outcome.fact_resets, 1);
  EXPECT_NE(outcome.message.find("door"), std::string::npos) << outcome.message;
}

// A fact whose predicate the domain's PDDL does not declare (a domain file older than the
// fact) is reported but not given to the task planner: the run goes on, refining the same
// plan again, instead of failing on the planner's unknown predicate.
TEST_F(FakeDomainPipeline, AFactTheDomainCannotStateIsReportedNotPlannedWith) {
  const RunOutcome outcome =
      run("[{name: door1, fails: 9}, {name: door2, fails: 0}]", 3, Deadline::in(30.0),
          "{knob: {plugin: uniform}}", "{plugin: test_doors, fact: jammed}");
  EXPECT_FALSE(outcome.solved);
  EXPECT_EQ(outcome.status, RunStatus::RefinementFailed) << outcome.message;
  EXPECT_EQ(outcome.task_plans, 4);  // door1's plan, refined again each time
  EXPECT_EQ(outcome.fact_resets, 0);
  EXPECT_EQ(outcome.facts, std::vector<std::string>{"(jammed door1)"});
  EXPECT_EQ(planText(outcome), "(pass door1 k_door1)");
}

TEST_F(FakeDomainPipeline, AParameterTypeWithoutASamplerIsAConfigErrorNamingIt) {
  // The domain does not check it: the Pipeline does, for every domain, once bound.
  try {
    run("[{name: door1, fails: 0}]", 5, Deadline::in(30.0), "{}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("doors.yaml: plugins.samplers: no sampler for parameter type 'knob'"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("configured: none"), std::string::npos) << message;
  }
}

TEST_F(FakeDomainPipeline, AParameterThatContradictsItsTypesDeclaredRoleIsRefused) {
  // The domain declares its knobs "grasp" parameters but binds them with no role: samplers
  // would read them wrongly, so the Pipeline says so before refining.
  try {
    run("[{name: door1, fails: 0}]", 5, Deadline::in(30.0), "{knob: {plugin: uniform}}",
        "{plugin: test_doors, knob_role: grasp}");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "parameter k_door1 of type 'knob' has role '', its type declares 'grasp'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(FakeDomainPipeline, ARobotThatStartsInCollisionPlansNothingAndSaysWithWhat) {
  const RunOutcome outcome =
      run("[{name: door1, fails: 0}]", 5, Deadline::in(30.0), "{knob: {plugin: uniform}}",
          "{plugin: test_doors, wall_at_start: true}");
  EXPECT_FALSE(outcome.solved);
  EXPECT_EQ(outcome.status, RunStatus::StartInCollision) << outcome.message;
  EXPECT_EQ(outcome.task_plans, 0);
  EXPECT_NE(outcome.message.find("wall"), std::string::npos) << outcome.message;
}

TEST_F(FakeDomainPipeline, ADeadlineThatHasPassedIsATimeout) {
  const RunOutcome outcome =
      run("[{name: door1, fails: 0}, {name: door2, fails: 0}]", 5, Deadline::in(1e-9));
  EXPECT_FALSE(outcome.solved);
  EXPECT_EQ(outcome.status, RunStatus::Timeout) << outcome.message;
}

}  // namespace
}  // namespace refinery
