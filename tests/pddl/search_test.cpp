#include <gtest/gtest.h>

#include "ff_task/ff_search.h"
#include "ff_task/grounding.h"
#include "pddl_samples.h"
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

}  // namespace
}  // namespace refinery::pddl
