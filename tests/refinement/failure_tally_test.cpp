// FailureTally (apps/lib): every failed step of every refinement is counted by the step's
// name and what failed, whether or not the planner was called, most frequent first.
#include <gtest/gtest.h>

#include "failure_tally.h"
#include "hook_problem.h"

namespace refinery {
namespace {

using test::HookProblem;

StepPlanning failing(StepOutcome::Kind kind, const std::string& detail, int planner_calls) {
  StepPlanning step;
  step.outcome.kind = kind;
  step.outcome.detail = detail;
  step.planner_calls = planner_calls;
  return step;
}

TEST(FailureTally, CountsEveryFailedStepByNameAndDetailMostFrequentFirst) {
  HookProblem problem;
  app::FailureTally tally;
  problem.setObserver(&tally);
  tally.onStart(problem);
  problem.next_step = failing(StepOutcome::Kind::PreconditionViolation, "no IK solution", 0);
  problem.motionPlan(1);
  problem.motionPlan(1);
  problem.next_step = failing(StepOutcome::Kind::MotionFailure, "goal in collision", 1);
  problem.motionPlan(0);
  problem.next_step.reused = true;  // told once, when it happened
  problem.motionPlan(0);
  problem.next_step = StepPlanning{};  // a success is no failure
  problem.motionPlan(0);

  ASSERT_EQ(tally.total(), 3u);
  const auto entries = tally.entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].step, "(op1)");
  EXPECT_EQ(entries[0].detail, "no IK solution");
  EXPECT_EQ(entries[0].count, 2u);
  EXPECT_EQ(entries[1].step, "(op0)");
  EXPECT_EQ(entries[1].count, 1u);
  EXPECT_EQ(app::failureSummary(tally, 1), "  2x (op1): no IK solution\n");
  EXPECT_EQ(tally.json()[1]["detail"], "goal in collision");
}

}  // namespace
}  // namespace refinery
