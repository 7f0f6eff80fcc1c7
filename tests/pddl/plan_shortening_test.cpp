// The FF plugin's plan post-processing (plugins/ff_task/plan_elimination.h): cycles cut,
// stretches replaced by one operator, removable actions removed, and nothing else.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ff_task/ff_search.h"
#include "ff_task/grounding.h"
#include "ff_task/plan_elimination.h"
#include "pddl_samples.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery::pddl {
namespace {

// Three rooms, two balls, one hand: kTinyDomain.
const char* kThreeRooms = R"PDDL(
(define (problem rooms) (:domain tiny)
  (:objects a b c - room ball1 ball2 - ball)
  (:init (at-robby a) (at ball1 a) (at ball2 a) (free))
  (:goal (at ball1 b)))
)PDDL";

class PlanShortening : public ::testing::Test {
 protected:
  PlanShortening()
      : task_(Task::fromStrings(test::kTinyDomain, kThreeRooms)), ground_(ground(task_)) {}

  /// The operator indices of steps written as "(move a b)".
  std::vector<std::size_t> ops(const std::vector<std::string>& steps) const {
    std::vector<std::size_t> out;
    for (const auto& text : steps) {
      bool found = false;
      for (std::size_t o = 0; o < ground_.operators.size() && !found; ++o) {
        const GroundOperator& op = ground_.operators[o];
        if (PlanStep{op.name, op.args}.toString() == text) {
          out.push_back(o);
          found = true;
        }
      }
      EXPECT_TRUE(found) << "no ground operator " << text;
    }
    return out;
  }

  std::vector<std::string> shortened(const std::vector<std::string>& steps) const {
    const auto applicable = [this](const State& s, std::vector<std::size_t>& out) {
      out.clear();
      for (std::size_t o = 0; o < ground_.operators.size(); ++o)
        if (holds(ground_.operators[o].precondition, s)) out.push_back(o);
    };
    std::vector<PlanStep> plan;
    for (std::size_t o : shortenPlan(ground_, ops(steps), applicable))
      plan.push_back(PlanStep{ground_.operators[o].name, ground_.operators[o].args});
    const PlanValidation v = validatePlan(task_, plan);
    EXPECT_TRUE(v.valid) << v.message;
    std::vector<std::string> out;
    for (const auto& step : plan) out.push_back(step.toString());
    return out;
  }

  Task task_;
  GroundTask ground_;
};

const std::vector<std::string> kShortest = {"(pick ball1 a)", "(move a b)", "(drop ball1 b)"};

TEST_F(PlanShortening, CutsACycle) {
  EXPECT_EQ(
      shortened({"(move a b)", "(move b a)", "(pick ball1 a)", "(move a b)", "(drop ball1 b)"}),
      kShortest);
}

TEST_F(PlanShortening, ReplacesTwoMovesByOne) {
  EXPECT_EQ(shortened({"(pick ball1 a)", "(move a c)", "(move c b)", "(drop ball1 b)"}), kShortest);
}

TEST_F(PlanShortening, RemovesAnActionAndWhatDependsOnIt) {
  // ball2 carried to c for nothing: without the pick its drop no longer applies, and the
  // walk there and back is a cycle.
  EXPECT_EQ(shortened({"(pick ball2 a)", "(move a c)", "(drop ball2 c)", "(move c a)",
                       "(pick ball1 a)", "(move a b)", "(drop ball1 b)"}),
            kShortest);
}

TEST_F(PlanShortening, KeepsAPlanWithoutDetours) {
  EXPECT_EQ(shortened(kShortest), kShortest);
}

TEST_F(PlanShortening, KeepsWhatTheGoalNeeds) {
  // Both balls to b: two trips, nothing to remove.
  Task task = Task::fromStrings(
      test::kTinyDomain,
      "(define (problem rooms) (:domain tiny) (:objects a b - room ball1 ball2 - ball)"
      " (:init (at-robby a) (at ball1 a) (at ball2 a) (free))"
      " (:goal (and (at ball1 b) (at ball2 b))))");
  FfOptions shorten;
  FfOptions keep;
  keep.shorten_plan = false;
  const TaskPlanResult a = ffSearch(task, shorten, Deadline::in(10.0));
  const TaskPlanResult b = ffSearch(task, keep, Deadline::in(10.0));
  ASSERT_TRUE(a.solved() && b.solved());
  EXPECT_LE(a.plan.size(), b.plan.size());
  EXPECT_EQ(a.plan.size(), 7u);  // pick, move, drop, move back, pick, move, drop
  EXPECT_TRUE(validatePlan(task, a.plan).valid);
}

}  // namespace
}  // namespace refinery::pddl
