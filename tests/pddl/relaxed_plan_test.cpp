// h_FF's view of negative preconditions: with complement atoms the relaxation counts the
// actions that make a negative precondition true; without them it drops the literal.
#include <gtest/gtest.h>

#include <string>

#include "ff_task/grounding.h"
#include "ff_task/relaxed_plan.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl {
namespace {

using ff_detail::RelaxedPlanGraph;

// A grasp blocked by whatever obstructs it (a forall over negative literals, as in
// pick_place): each blocker must be moved away, and moving it away has a conditional
// delete, so both the plain and the conditional case are seen.
const char* const kObstructionDomain = R"(
(define (domain blocked) (:requirements :strips :negative-preconditions :typing
                                        :universal-preconditions :conditional-effects)
  (:types obj)
  (:predicates (obstructs ?x - obj ?o - obj) (held ?o - obj) (sticky ?x - obj) (done))
  (:action move-away :parameters (?x - obj ?o - obj)
    :precondition (obstructs ?x ?o)
    :effect (and (when (not (sticky ?x)) (not (obstructs ?x ?o)))))
  (:action grasp :parameters (?o - obj)
    :precondition (forall (?x - obj) (not (obstructs ?x ?o)))
    :effect (held ?o)))
)";

std::string problem(const std::string& init, const std::string& goal) {
  return "(define (problem p) (:domain blocked) (:objects a b c - obj) (:init " + init +
         ") (:goal " + goal + "))";
}

struct Heuristics {
  int layered;
  int add;
};

Heuristics evaluateStart(const std::string& init, const std::string& goal, bool negated) {
  const Task task = Task::fromStrings(kObstructionDomain, problem(init, goal));
  const GroundTask ground_task = ground(task);
  RelaxedPlanGraph rpg(ground_task, negated);
  const State start = initialState(ground_task);
  return {rpg.evaluate(start, nullptr), rpg.evaluateAdd(start, nullptr)};
}

TEST(RelaxedPlan, ComplementAtomsCountTheMovesThatClearAnObstruction) {
  const std::string blocked = "(obstructs b a) (obstructs c a)";
  // Two blockers to move away, then the grasp.
  const Heuristics with = evaluateStart(blocked, "(held a)", true);
  EXPECT_EQ(with.layered, 3);
  EXPECT_EQ(with.add, 3);
  // Without complements the negative precondition costs nothing: the grasp alone.
  const Heuristics without = evaluateStart(blocked, "(held a)", false);
  EXPECT_EQ(without.layered, 1);
  EXPECT_EQ(without.add, 1);
  // Nothing in the way: both agree.
  EXPECT_EQ(evaluateStart("", "(held a)", true).add, 1);
}

TEST(RelaxedPlan, ANegativeConditionThatNeverHoldsMakesTheGoalUnreachable) {
  // A sticky blocker never moves away: relaxed-unreachable, seen only with complements.
  const std::string stuck = "(obstructs b a) (sticky b)";
  EXPECT_EQ(evaluateStart(stuck, "(held a)", true).add, ff_detail::kInfinity);
  EXPECT_EQ(evaluateStart(stuck, "(held a)", true).layered, ff_detail::kInfinity);
  EXPECT_EQ(evaluateStart(stuck, "(held a)", false).add, 1);
}

TEST(RelaxedPlan, NegativeGoalsAreCountedWithComplements) {
  const std::string blocked = "(obstructs b a)";
  EXPECT_EQ(evaluateStart(blocked, "(not (obstructs b a))", true).add, 1);
  EXPECT_EQ(evaluateStart(blocked, "(not (obstructs b a))", true).layered, 1);
  EXPECT_EQ(evaluateStart(blocked, "(not (obstructs b a))", false).add, 0);
}

}  // namespace
}  // namespace refinery::pddl
