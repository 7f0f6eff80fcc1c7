#include <gtest/gtest.h>

#include "ff_task/ff_search.h"
#include "ff_task/grounding.h"
#include "pddl_samples.h"
#include "refinery/pddl/problem_builder.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery::pddl {
namespace {

TaskPlanResult solve(const Task& task, FfOptions options = {}) {
  return ffSearch(task, options, Deadline::in(10.0));
}

TEST(PddlGrounding, KeepsOnlyReachableActions) {
  const Task task = Task::fromStrings(test::kTinyDomain, test::kTinyProblem);
  const GroundTask g = ground(task);
  // move a->a, a->b, b->a, b->b; pick ball1 a (ball1 is never in b before a drop, but a
  // drop in b makes it reachable): pick ball1 a, pick ball1 b; drop ball1 a, drop ball1 b.
  EXPECT_EQ(g.operators.size(), 8u);
  for (const auto& op : g.operators) EXPECT_NE(op.name, "");
  EXPECT_EQ(g.init.size(), 3u);
}

TEST(PddlGrounding, PrunesActionsWhosePreconditionIsUnreachable) {
  const std::string problem =
      "(define (problem p) (:domain tiny) (:objects a b - room ball1 - ball)"
      " (:init (at-robby a) (at ball1 a)) (:goal (at ball1 b)))";  // no (free): no pick
  const Task task = Task::fromStrings(test::kTinyDomain, problem);
  const GroundTask g = ground(task);
  for (const auto& op : g.operators) EXPECT_EQ(op.name, "move");
  const TaskPlanResult r = solve(task);
  EXPECT_EQ(r.status, TaskPlanStatus::Unsolvable);
  EXPECT_EQ(r.stats.expanded, 0u);  // refused from the relaxation, without searching
}

TEST(PddlSearch, ForallPreconditionBlocksAnObstructedGrasp) {
  Task task = Task::fromStrings(test::kManipulationDomain, test::kManipulationProblem);
  const TaskPlanResult direct = solve(task);
  ASSERT_TRUE(direct.solved()) << direct.message;
  EXPECT_EQ(direct.plan.size(), 2u);  // grasp can1, place can1 goal

  task.addInitFact("(obstructs can2 gp_can1 can1)");
  const TaskPlanResult r = solve(task);
  ASSERT_TRUE(r.solved()) << r.message;
  ASSERT_GE(r.plan.size(), 4u);  // can2 must be moved away first
  EXPECT_EQ(r.plan.front().action, "grasp");
  EXPECT_EQ(r.plan.front().arguments.front(), "can2");
  const PlanValidation v = validatePlan(task, r.plan);
  EXPECT_TRUE(v.valid) << v.message;
}

TEST(PddlSearch, ExhaustedSearchSpaceIsUnsolvable) {
  // The relaxation reaches the goal (it ignores the delete of (free)) but no real plan
  // exists: two balls, one hand, and a drop that needs an empty hand.
  const std::string domain = R"(
  (define (domain trap) (:requirements :strips :negative-preconditions)
    (:predicates (free) (has ?b) (done ?b))
    (:action take :parameters (?b) :precondition (and (free) (not (done ?b)))
      :effect (and (has ?b) (not (free))))
    (:action finish :parameters (?b) :precondition (has ?b) :effect (done ?b)))
  )";
  const std::string problem =
      "(define (problem p) (:domain trap) (:objects x y) (:init (free))"
      " (:goal (and (done x) (done y))))";
  const Task task = Task::fromStrings(domain, problem);
  for (bool ehc : {true, false}) {
    FfOptions options;
    options.ehc = ehc;
    const TaskPlanResult r = solve(task, options);
    EXPECT_EQ(r.status, TaskPlanStatus::Unsolvable) << r.message;
    EXPECT_GT(r.stats.expanded, 0u);
  }
  // EHC alone is incomplete: its failure is not a proof of unsolvability.
  FfOptions ehc_only;
  ehc_only.fallback = false;
  const TaskPlanResult r = solve(task, ehc_only);
  EXPECT_EQ(r.status, TaskPlanStatus::Error) << r.message;
}

TEST(PddlSearch, ConditionalEffectsDisjunctionsAndActionCosts) {
  const std::string domain = R"(
  (define (domain adl) (:requirements :adl :action-costs)
    (:types switch)
    (:predicates (on ?s - switch) (lit) (ready))
    (:functions (total-cost) (weight ?s - switch))
    (:action flip :parameters (?s - switch)
      :precondition (or (ready) (not (on ?s)))
      :effect (and (on ?s) (increase (total-cost) (weight ?s))
                   (when (forall (?t - switch) (imply (not (= ?t ?s)) (on ?t))) (lit)))))
  )";
  const std::string problem =
      "(define (problem p) (:domain adl) (:objects s1 s2 s3 - switch)"
      " (:init (= (weight s1) 2) (= (weight s2) 3) (= (weight s3) 5))"
      " (:goal (and (lit) (exists (?s - switch) (on ?s)))) (:metric minimize (total-cost)))";
  const Task task = Task::fromStrings(domain, problem);
  const TaskPlanResult r = solve(task);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.plan.size(), 3u);
  EXPECT_DOUBLE_EQ(r.cost, 10.0);
  const PlanValidation v = validatePlan(task, r.plan);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_DOUBLE_EQ(v.cost, 10.0);
}

TEST(PddlSearch, DisjunctiveGoalAndTimeout) {
  const Task task =
      Task::fromStrings(test::kTinyDomain,
                        "(define (problem p) (:domain tiny) (:objects a b - room ball1 - ball)"
                        " (:init (at-robby a) (at ball1 a) (free))"
                        " (:goal (or (carry ball1) (at-robby b))))");
  const TaskPlanResult r = solve(task);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.plan.size(), 1u);  // the goal operator is not part of the plan
  EXPECT_TRUE(validatePlan(task, r.plan).valid);

  const TaskPlanResult late = ffSearch(task, {}, Deadline::at(Deadline::Clock::now()));
  EXPECT_EQ(late.status, TaskPlanStatus::Timeout);
}

/// The tiny domain with two balls in room a, both to go to room b (one hand: one at a
/// time), the goal agenda's stages as given.
Task twoBallsWithAgenda(const std::vector<std::string>& stage_balls) {
  ProblemBuilder builder("two-balls", "tiny", "two balls (test)");
  builder.objects({"a", "b"}, "room").objects({"ball1", "ball2"}, "ball");
  builder.fact("at-robby", {"a"}).fact("at", {"ball1", "a"}).fact("at", {"ball2", "a"});
  builder.fact("free", {});
  builder.goal("at", {"ball1", "b"}).goal("at", {"ball2", "b"});
  for (const auto& ball : stage_balls) builder.goalStage({{"at", {ball, "b"}}});
  return Task(Task::parseDomain(test::kTinyDomain, "tiny.pddl"), builder.problem());
}

/// Where in `plan` `ball` is dropped in room b (-1: never).
int dropIndex(const std::vector<PlanStep>& plan, const std::string& ball) {
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (plan[i].action == "drop" && plan[i].arguments == std::vector<std::string>{ball, "b"})
      return static_cast<int>(i);
  return -1;
}

TEST(PddlGoalAgenda, StagesAreReachedInTheOrderTheProblemGives) {
  for (const auto& order :
       {std::vector<std::string>{"ball2", "ball1"}, std::vector<std::string>{"ball1", "ball2"}}) {
    const Task task = twoBallsWithAgenda(order);
    ASSERT_EQ(ground(task).goal_agenda.size(), 2u);
    const TaskPlanResult r = solve(task);
    ASSERT_TRUE(r.solved()) << r.message;
    EXPECT_TRUE(validatePlan(task, r.plan).valid);
    const int first = dropIndex(r.plan, order[0]);
    const int second = dropIndex(r.plan, order[1]);
    EXPECT_GE(first, 0) << order[0];
    EXPECT_GT(second, first) << order[0] << " is the first stage";
  }
}

TEST(PddlGoalAgenda, AnAgendaAtomOutsideTheGoalIsNoAgenda) {
  ProblemBuilder builder("p", "tiny", "agenda outside the goal (test)");
  builder.objects({"a", "b"}, "room").objects({"ball1"}, "ball");
  builder.fact("at-robby", {"a"}).fact("at", {"ball1", "a"}).fact("free", {});
  builder.goal("at", {"ball1", "b"});
  builder.goalStage({{"at-robby", {"b"}}}).goalStage({{"at", {"ball1", "b"}}});
  const Task task(Task::parseDomain(test::kTinyDomain, "tiny.pddl"), builder.problem());
  EXPECT_TRUE(ground(task).goal_agenda.empty());
  EXPECT_TRUE(solve(task).solved());
}

TEST(PddlGoalAgenda, AStageThatLeadsIntoADeadEndFallsBackToTheWholeTask) {
  // Hill-climbing to the first stage's (p) takes the one-step way, which uses up the key
  // that (q) needs: the second stage has no plan from there, the whole task has one.
  const char* domain = R"PDDL(
(define (domain key) (:requirements :strips)
  (:predicates (key) (p) (half) (q))
  (:action quick-p :parameters () :precondition (key) :effect (and (p) (not (key))))
  (:action start-p :parameters () :precondition (and) :effect (half))
  (:action finish-p :parameters () :precondition (half) :effect (p))
  (:action make-q :parameters () :precondition (key) :effect (q))))PDDL";
  ProblemBuilder builder("p", "key", "dead-end agenda (test)");
  builder.fact("key", {}).goal("p", {}).goal("q", {});
  builder.goalStage({{"p", {}}}).goalStage({{"q", {}}});
  const Task task(Task::parseDomain(domain, "key.pddl"), builder.problem());
  // The first stage alone is reached the quick way, so the second one starts without key.
  ProblemBuilder first_stage("p", "key", "the first stage alone (test)");
  first_stage.fact("key", {}).goal("p", {});
  const TaskPlanResult quick =
      solve(Task(Task::parseDomain(domain, "key.pddl"), first_stage.problem()));
  ASSERT_TRUE(quick.solved()) << quick.message;
  ASSERT_EQ(quick.plan.size(), 1u);
  ASSERT_EQ(quick.plan[0].action, "quick-p");

  const TaskPlanResult r = solve(task);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(validatePlan(task, r.plan).valid);
}

}  // namespace
}  // namespace refinery::pddl
