#pragma once
/// @file
/// The conformance suite every Domain must pass (Refinery's `pick_place` and `stack` do; so
/// should a third-party one, e.g. sdk/domain_template). GoogleTest, value-parameterised
/// over a setup that says how to make the domain, the plugins a refinement needs and one
/// problem.
///
/// Use it from ONE test source of your project (it defines the tests):
///
///     #include <refinery/sdk/conformance/domain.h>
///     using refinery::testing::DomainConformance;   // the fixture
///     INSTANTIATE_TEST_SUITE_P(MyDomain, DomainConformance,
///         ::testing::Values(refinery::testing::DomainSetup{"my_domain", ...}),
///         refinery::testing::DomainSetup::name);
///
/// What is checked (each a TEST_P below): parameter types are unique and roles come from
/// the shared vocabulary (plan_steps.h); a problem has a scene, a description and a PDDL
/// problem that parses against the domain's PDDL; the same source and seed give the same
/// problem; an unknown key of the problem mapping is a ConfigError naming it; a symbolic
/// plan binds to typed steps whose arguments name real parameters, each sample context
/// carries the parameter's type, bounds and the steps, and samples stay inside the bounds;
/// an action the domain does not know is an Error; randomized refinement solves the
/// problem (when `solvable`) and the trajectories re-check as collision-free in a fresh
/// world; every failure fact a step can raise is a fact of the domain's PDDL (the task
/// still parses with it).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/collision_world.h"
#include "refinery/deadline.h"
#include "refinery/domain.h"
#include "refinery/error.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pddl/task.h"
#include "refinery/plan_steps.h"
#include "refinery/refinement/refiner.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"
#include "refinery/scene.h"
#include "refinery/task_planner.h"

namespace refinery::testing {

/// How to make a domain and what one refinement of one of its problems needs.
struct DomainSetup {
  std::string label;  ///< a C identifier: it names the instantiated tests
  std::function<std::shared_ptr<Domain>()> make_domain;
  std::function<std::shared_ptr<CollisionWorld>()> make_world;
  std::function<std::shared_ptr<MotionPlanner>()> make_motion_planner;
  std::function<std::shared_ptr<TaskPlanner>()> make_task_planner;
  /// A sampler for parameter type `type` (e.g. Refinery's `uniform`).
  std::function<std::shared_ptr<ParameterSampler>(const std::string& type)> make_sampler;
  std::string problem_yaml;          ///< the config's `problem:` mapping
  std::filesystem::path config_dir;  ///< relative paths in it resolve here
  std::string config_file = "conformance.yaml";
  std::uint64_t seed = 1;
  bool solvable = true;  ///< randomized refinement is expected to solve the problem
  std::size_t max_iterations = 200;

  static std::string name(const ::testing::TestParamInfo<DomainSetup>& info) {
    return info.param.label;
  }
};

inline void PrintTo(const DomainSetup& setup, std::ostream* os) {
  *os << setup.label;
}

class DomainConformance : public ::testing::TestWithParam<DomainSetup> {
 protected:
  void SetUp() override { domain_ = GetParam().make_domain(); }

  ProblemSource source(const std::string& extra_yaml = "") const {
    ProblemSource s;
    s.settings = YAML::Load(GetParam().problem_yaml);
    if (!extra_yaml.empty()) {
      const YAML::Node extra = YAML::Load(extra_yaml);
      for (const auto& item : extra) s.settings[item.first.as<std::string>()] = item.second;
    }
    s.config_file = GetParam().config_file;
    s.config_dir = GetParam().config_dir;
    s.seed = GetParam().seed;
    return s;
  }

  std::unique_ptr<DomainProblem> makeProblem() const {
    const auto world = GetParam().make_world();
    return domain_->makeProblem(source(), *world);
  }

  /// The domain's PDDL with the problem's tree, checked against it (as the Pipeline does).
  pddl::Task task(const DomainProblem& problem, const std::vector<std::string>& facts = {}) const {
    pddl::Task task(pddl::Task::parseDomain(domain_->pddlDomain(), domain_->pddlSource()),
                    problem.pddlProblem());
    for (const auto& fact : facts) task.addInitFact(fact);
    return task;
  }

  std::vector<PlanStep> plan(const DomainProblem& problem) const {
    const auto planner = GetParam().make_task_planner();
    const TaskPlanResult result = planner->plan(task(problem), Deadline::in(60.0));
    EXPECT_TRUE(result.solved()) << result.message;
    return result.plan;
  }

  /// Everything a bind needs, kept alive together.
  struct Bound {
    std::shared_ptr<CollisionWorld> world;
    std::shared_ptr<MotionPlanner> motion_planner;
    std::vector<std::shared_ptr<ParameterSampler>> samplers;
    std::unique_ptr<WorldMemo> memo;
    std::unique_ptr<BoundPlan> plan;
  };

  Bound bind(const DomainProblem& problem, const std::vector<PlanStep>& steps) const {
    Bound b;
    b.world = GetParam().make_world();
    populateCollisionWorld(problem.initialState().scene, *b.world);
    b.motion_planner = GetParam().make_motion_planner();
    BindContext context;
    context.world = b.world.get();
    context.motion_planner = b.motion_planner.get();
    for (const auto& info : domain_->parameterTypes()) {
      b.samplers.push_back(GetParam().make_sampler(info.type));
      context.samplers[info.type] = b.samplers.back().get();
    }
    context.deadline = Deadline::in(120.0);
    context.rng = Rng(GetParam().seed).fork("conformance");
    context.world_memo = &b.memo;
    b.plan = domain_->bind(problem, steps, context);
    return b;
  }

  std::shared_ptr<Domain> domain_;
};

TEST_P(DomainConformance, ParameterTypesAreUniqueAndRolesComeFromTheVocabulary) {
  const auto types = domain_->parameterTypes();
  ASSERT_FALSE(types.empty());
  std::set<std::string> seen;
  for (const auto& t : types) {
    EXPECT_FALSE(t.type.empty());
    EXPECT_TRUE(seen.insert(t.type).second) << "parameter type listed twice: " << t.type;
  }
  const std::set<std::string> vocabulary{std::string(roles::kObject), std::string(roles::kGrasp),
                                         std::string(roles::kPlace),  std::string(roles::kBase),
                                         std::string(roles::kArm),    std::string(roles::kSupport)};
  const std::vector<std::string> plan_roles = domain_->planRoles();
  for (const auto& role : plan_roles)
    EXPECT_EQ(vocabulary.count(role), 1u) << "role '" << role << "' is not in plan_steps.h";
  // Each type says what its values mean: a role of the domain's (or none), a frame and one
  // coordinate per component.
  for (const auto& t : types) {
    if (!t.role.empty()) {
      EXPECT_NE(std::find(plan_roles.begin(), plan_roles.end(), t.role), plan_roles.end())
          << t.type << ": role '" << t.role << "' is not one of the domain's planRoles()";
    }
    EXPECT_FALSE(t.frame.empty()) << t.type << " declares no frame";
    EXPECT_FALSE(t.coordinates.empty()) << t.type << " declares no coordinates";
  }
  EXPECT_FALSE(domain_->pddlSource().empty());
}

TEST_P(DomainConformance, AProblemHasASceneADescriptionAndPddlThatParses) {
  const auto problem = makeProblem();
  ASSERT_NE(problem, nullptr);
  ASSERT_NE(problem->scene(), nullptr);
  EXPECT_FALSE(problem->description().empty());
  const GeometricState initial = problem->initialState();
  EXPECT_EQ(&initial.scene.scene(), problem->scene().get());
  EXPECT_NO_THROW(task(*problem));
}

TEST_P(DomainConformance, TheSameSourceAndSeedGiveTheSameProblem) {
  const auto a = makeProblem();
  const auto b = makeProblem();
  EXPECT_EQ(task(*a).problemText(), task(*b).problemText());
  EXPECT_EQ(a->description(), b->description());
}

TEST_P(DomainConformance, AnUnknownProblemKeyIsAConfigErrorNamingIt) {
  const auto world = GetParam().make_world();
  try {
    domain_->makeProblem(source("{conformance_no_such_key: 1}"), *world);
    FAIL() << "an unknown key of the problem mapping was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("conformance_no_such_key"), std::string::npos) << e.what();
  }
}

TEST_P(DomainConformance, APlanBindsToTypedStepsAndSamplesStayInTheirBounds) {
  const auto problem = makeProblem();
  const std::vector<PlanStep> steps = plan(*problem);
  ASSERT_FALSE(steps.empty());
  Bound b = bind(*problem, steps);
  BoundPlan& bound = *b.plan;
  ASSERT_EQ(bound.steps().size(), bound.operatorCount());
  const auto& params = bound.parameters();
  std::set<std::string> types;
  for (const auto& t : domain_->parameterTypes()) types.insert(t.type);
  for (std::size_t op = 0; op < bound.operatorCount(); ++op) {
    EXPECT_FALSE(bound.operatorName(op).empty());
    EXPECT_EQ(bound.steps()[op].action, steps[op].action);
    for (const auto& argument : bound.steps()[op].arguments) {
      EXPECT_LT(argument.parameter, static_cast<int>(params.size())) << argument.name;
      if (argument.parameter >= 0) {
        EXPECT_EQ(params[argument.parameter].name, argument.name);
      }
    }
    for (int p : bound.operatorParameters(op)) {
      ASSERT_GE(p, 0);
      ASSERT_LT(p, static_cast<int>(params.size()));
      EXPECT_FALSE(params[p].fixed) << params[p].name;
    }
  }
  Rng rng(GetParam().seed);
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (params[p].fixed) continue;
    EXPECT_EQ(types.count(params[p].type), 1u) << params[p].type;
    for (const auto& t : domain_->parameterTypes()) {
      if (t.type != params[p].type) continue;
      EXPECT_EQ(params[p].role, t.role) << params[p].name << ": the role its type declares";
      EXPECT_EQ(static_cast<std::size_t>(params[p].bounds.dimension()), t.coordinates.size())
          << params[p].name << ": one dimension per declared coordinate";
    }
    const SampleContext context = bound.sampleContext(static_cast<int>(p));
    EXPECT_EQ(context.type, params[p].type);
    EXPECT_EQ(context.index, static_cast<int>(p));
    EXPECT_EQ(context.steps, &bound.steps());
    EXPECT_EQ(context.bounds.dimension(), params[p].bounds.dimension());
    bound.sample(static_cast<int>(p), rng);  // core counts it and checks its dimension
    EXPECT_TRUE(params[p].assigned);
    EXPECT_TRUE(params[p].bounds.contains(params[p].value.values)) << params[p].name;
  }
}

TEST_P(DomainConformance, AnActionTheDomainDoesNotKnowIsAnError) {
  const auto problem = makeProblem();
  EXPECT_THROW(bind(*problem, {PlanStep{"conformance-no-such-action", {}}}), Error);
}

TEST_P(DomainConformance, RandomizedRefinementSolvesAndTheTrajectoriesRecheck) {
  if (!GetParam().solvable) GTEST_SKIP() << "the setup says its problem is not solvable";
  const auto problem = makeProblem();
  Bound b = bind(*problem, plan(*problem));
  RandomizedRefinementSettings settings;
  settings.max_iterations = GetParam().max_iterations;
  Rng rng(GetParam().seed);
  const RefinementResult result = refineRandomized(*b.plan, settings, rng, Deadline::in(120.0));
  ASSERT_TRUE(result.solved) << result.message;
  const std::vector<Trajectory> trajectories = b.plan->trajectories();
  ASSERT_FALSE(trajectories.empty());
  for (const auto& t : trajectories) {
    EXPECT_FALSE(t.waypoints.empty()) << t.action;
    for (const auto& w : t.waypoints)
      EXPECT_EQ(static_cast<std::size_t>(w.size()), t.joint_names.size()) << t.action;
  }
  const auto world = GetParam().make_world();
  populateCollisionWorld(problem->initialState().scene, *world);
  const TrajectoryValidation validation = domain_->validate(*problem, trajectories, *world);
  EXPECT_TRUE(validation.valid) << validation.first_failure;
  EXPECT_GT(validation.states_checked, 0u);
}

TEST_P(DomainConformance, FailureFactsAreFactsOfTheDomain) {
  const auto problem = makeProblem();
  Bound b = bind(*problem, plan(*problem));
  // A motion failure that blames every scene body: the domain raises what it would.
  StepOutcome failure;
  failure.kind = StepOutcome::Kind::MotionFailure;
  failure.detail = "conformance: everything collides";
  const auto& robot_links = problem->initialState().robot.model().links();
  const std::string link = robot_links.empty() ? "link" : robot_links.front().name;
  for (const auto& body : problem->scene()->bodies()) {
    Contact contact;
    contact.body_a = link;
    contact.body_b = body.name;
    failure.collisions.contacts.push_back(contact);
  }
  std::vector<std::string> facts;
  for (std::size_t op = 0; op < b.plan->operatorCount(); ++op) {
    for (const auto& fact : b.plan->failureFacts(op, failure)) {
      EXPECT_EQ(fact.front(), '(') << fact;
      facts.push_back(fact);
    }
  }
  EXPECT_NO_THROW(task(*problem, facts)) << "facts: " << facts.size();
}

}  // namespace refinery::testing
