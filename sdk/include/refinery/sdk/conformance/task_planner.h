#pragma once
/// @file
/// The conformance suite every TaskPlanner must pass (Refinery's "ff" does): basic
/// contracts on small STRIPS tasks. GoogleTest, value-parameterised over a factory.
///
/// Use it from ONE test source of your project (it defines the tests):
///
///     #include <refinery/sdk/conformance/task_planner.h>
///     using refinery::testing::TaskPlannerConformance;   // the fixture
///     INSTANTIATE_TEST_SUITE_P(MyPlanner, TaskPlannerConformance,
///         ::testing::Values(refinery::testing::TaskPlannerFactoryParam{
///             "my_planner", [] { return std::shared_ptr<refinery::TaskPlanner>(makeMine()); }}),
///         refinery::testing::TaskPlannerFactoryParam::name);
///
/// What is checked: a one-step and a three-step task are solved with plans that the
/// independent validator (refinery/pddl/validator.h) accepts; a task whose goal is
/// reachable in the relaxation but not in fact (it needs a switch both on and off) is
/// Unsolvable; the same task over 2^20 states with a deadline that has already passed is a
/// Timeout; plan() can be called again after each of these.

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "refinery/deadline.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"
#include "refinery/task_planner.h"

namespace refinery::testing {

using TaskPlannerFactoryFn = std::function<std::shared_ptr<TaskPlanner>()>;

struct TaskPlannerFactoryParam {
  std::string label;  ///< a C identifier: it names the instantiated tests
  TaskPlannerFactoryFn make;
  /// The deadline of the solvable and the small unsolvable tasks, seconds (it only bounds
  /// a hang).
  double solve_seconds = 30.0;

  static std::string name(const ::testing::TestParamInfo<TaskPlannerFactoryParam>& info) {
    return info.param.label;
  }
};

inline void PrintTo(const TaskPlannerFactoryParam& param, std::ostream* os) {
  *os << param.label;
}

/// A robot carries a ball between rooms: `steps` is 1 (the ball is already held) or 3.
inline pddl::Task conformanceDeliveryTask(int steps) {
  const char* domain = R"PDDL(
(define (domain conformance-delivery)
  (:requirements :strips :typing)
  (:types room ball)
  (:predicates (at-robot ?r - room) (at ?b - ball ?r - room) (holding ?b - ball) (free))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robot ?from)
    :effect (and (at-robot ?to) (not (at-robot ?from))))
  (:action pick :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robot ?r) (free))
    :effect (and (holding ?b) (not (at ?b ?r)) (not (free))))
  (:action drop :parameters (?b - ball ?r - room)
    :precondition (and (holding ?b) (at-robot ?r))
    :effect (and (at ?b ?r) (free) (not (holding ?b)))))
)PDDL";
  const std::string init =
      steps == 1 ? "(at-robot b) (holding ball1)" : "(at-robot a) (at ball1 a) (free)";
  const std::string problem = "(define (problem conformance-delivery-" + std::to_string(steps) +
                              ") (:domain conformance-delivery)\n"
                              "  (:objects a b - room ball1 - ball)\n"
                              "  (:init " +
                              init +
                              ")\n"
                              "  (:goal (at ball1 b)))\n";
  return pddl::Task::fromStrings(domain, problem, "conformance_delivery.pddl",
                                 "conformance_delivery_problem.pddl");
}

/// Switches that are on or off; `finish` needs one switch on AND off at once, which the
/// delete relaxation allows but no real state does. `switches` of them span 2^switches
/// states, all of which a complete planner has to visit to prove there is no plan.
inline pddl::Task conformanceImpossibleTask(int switches) {
  const char* domain = R"PDDL(
(define (domain conformance-switches)
  (:requirements :strips :typing)
  (:types switch)
  (:predicates (on ?s - switch) (off ?s - switch) (done))
  (:action turn-on :parameters (?s - switch)
    :precondition (off ?s) :effect (and (on ?s) (not (off ?s))))
  (:action turn-off :parameters (?s - switch)
    :precondition (on ?s) :effect (and (off ?s) (not (on ?s))))
  (:action finish :parameters (?s - switch)
    :precondition (and (on ?s) (off ?s)) :effect (done)))
)PDDL";
  std::string objects, init;
  for (int i = 0; i < switches; ++i) {
    objects += " s" + std::to_string(i);
    init += " (off s" + std::to_string(i) + ")";
  }
  const std::string problem =
      "(define (problem conformance-switches) (:domain conformance-switches)\n"
      "  (:objects" +
      objects +
      " - switch)\n"
      "  (:init" +
      init +
      ")\n"
      "  (:goal (done)))\n";
  return pddl::Task::fromStrings(domain, problem, "conformance_switches.pddl",
                                 "conformance_switches_problem.pddl");
}

class TaskPlannerConformance : public ::testing::TestWithParam<TaskPlannerFactoryParam> {
 protected:
  void SetUp() override {
    planner_ = GetParam().make();
    ASSERT_TRUE(planner_) << "the planner factory returned null";
  }
  Deadline solveDeadline() const { return Deadline::in(GetParam().solve_seconds); }
  std::shared_ptr<TaskPlanner> planner_;
};

}  // namespace refinery::testing

namespace refinery::testing {

TEST_P(TaskPlannerConformance, SolvesTrivialTasksWithValidPlans) {
  for (int steps : {1, 3}) {
    const pddl::Task task = conformanceDeliveryTask(steps);
    const TaskPlanResult result = planner_->plan(task, solveDeadline());
    ASSERT_EQ(result.status, TaskPlanStatus::Solved) << steps << " steps: " << result.message;
    EXPECT_TRUE(result.solved());
    EXPECT_EQ(result.plan.size(), static_cast<std::size_t>(steps));
    const pddl::PlanValidation check = pddl::validatePlan(task, result.plan);
    EXPECT_TRUE(check.valid) << check.message;
  }
}

TEST_P(TaskPlannerConformance, ReportsAnImpossibleTaskAsUnsolvable) {
  const pddl::Task task = conformanceImpossibleTask(3);
  const TaskPlanResult result = planner_->plan(task, solveDeadline());
  EXPECT_EQ(result.status, TaskPlanStatus::Unsolvable) << result.message;
  EXPECT_TRUE(result.plan.empty());
  // And it still plans afterwards.
  EXPECT_EQ(planner_->plan(conformanceDeliveryTask(3), solveDeadline()).status,
            TaskPlanStatus::Solved);
}

TEST_P(TaskPlannerConformance, PassedDeadlineIsATimeout) {
  const pddl::Task task = conformanceImpossibleTask(20);
  const Deadline passed = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  const TaskPlanResult result = planner_->plan(task, passed);
  EXPECT_EQ(result.status, TaskPlanStatus::Timeout)
      << toString(result.status) << ": " << result.message;
  EXPECT_FALSE(result.solved());
  EXPECT_EQ(planner_->plan(conformanceDeliveryTask(3), solveDeadline()).status,
            TaskPlanStatus::Solved);
}

}  // namespace refinery::testing
