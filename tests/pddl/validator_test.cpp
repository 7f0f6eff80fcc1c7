#include <gtest/gtest.h>

#include "pddl_samples.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery::pddl {
namespace {

const Task& tiny() {
  static const Task task = Task::fromStrings(test::kTinyDomain, test::kTinyProblem);
  return task;
}

TEST(PddlValidator, AcceptsACorrectPlanAndCountsItsCost) {
  const auto plan = parsePlan("(pick ball1 a)\n(move a b)\n(drop ball1 b)\n");
  const PlanValidation v = validatePlan(tiny(), plan);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, 3.0);
}

TEST(PddlValidator, NamesTheFirstFailingPrecondition) {
  const auto plan = parsePlan("(move a b)\n(pick ball1 b)\n(drop ball1 b)\n");
  const PlanValidation v = validatePlan(tiny(), plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 1u);
  EXPECT_EQ(v.message, "step 1 (pick ball1 b): precondition (at ball1 b) does not hold");
}

TEST(PddlValidator, NamesTheUnmetGoal) {
  const PlanValidation v = validatePlan(tiny(), parsePlan("(pick ball1 a)\n(drop ball1 a)\n"));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 2u);
  EXPECT_EQ(v.message, "the goal is not reached: (at ball1 b) does not hold");
}

TEST(PddlValidator, RefusesUnknownActionsObjectsAndWrongTypes) {
  EXPECT_NE(validatePlan(tiny(), parsePlan("(fly a b)")).message.find("unknown action 'fly'"),
            std::string::npos);
  EXPECT_NE(
      validatePlan(tiny(), parsePlan("(move a)")).message.find("takes 2 argument(s), 1 given"),
      std::string::npos);
  EXPECT_NE(validatePlan(tiny(), parsePlan("(move a c)")).message.find("unknown object 'c'"),
            std::string::npos);
  EXPECT_NE(validatePlan(tiny(), parsePlan("(move a ball1)"))
                .message.find("'ball1' is not of the type of ?to"),
            std::string::npos);
}

TEST(PddlValidator, ExplainsAFailingForall) {
  Task task = Task::fromStrings(test::kManipulationDomain, test::kManipulationProblem);
  task.addInitFact("(obstructs can2 gp_can1 can1)");
  const PlanValidation v = validatePlan(task, parsePlan("(grasp can1 gp_can1 table)"));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.message,
            "step 0 (grasp can1 gp_can1 table): precondition (forall ...) fails for ?o = can2: "
            "(not (obstructs can2 gp_can1 can1)) does not hold");
  // Moving the obstruction away first makes the grasp valid.
  const PlanValidation ok = validatePlan(
      task, parsePlan("(grasp can2 gp_can2 spare)\n(place can2 spare)\n(grasp can1 gp_can1 table)\n"
                      "(place can1 goal)\n"));
  EXPECT_TRUE(ok.valid) << ok.message;
}

TEST(PddlValidator, ParsesIpcPlansWithTimestampsAndComments) {
  const auto plan = parsePlan(
      "; a plan\n0.000: (PICK ball1 a) [1]\n\n1: (move a b) ; go\n(drop ball1 b)\n; cost = 3 (unit "
      "cost)\n");
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].toString(), "(pick ball1 a)");
  EXPECT_EQ(plan[1].toString(), "(move a b)");
  try {
    parsePlan("(move a b)\nmove a b\n", "plan.txt");
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_EQ(std::string(e.what()), "plan.txt:2:1: expected a plan step such as (action arg ...)");
  }
}

}  // namespace
}  // namespace refinery::pddl
