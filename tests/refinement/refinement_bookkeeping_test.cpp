// RefinementProblem's public calls are core's: they count every sample, IK check and
// planner call, tell the observer, and refuse a sampler's value of the wrong dimension or
// outside its parameter's bounds, whatever problem implements the hooks behind them.
#include <gtest/gtest.h>

#include <cmath>

#include <vector>

#include "hook_problem.h"
#include "refinery/error.h"

namespace refinery {
namespace {

using test::HookProblem;

/// Records the events, in order, as text.
class Recorder final : public RefinementObserver {
 public:
  std::vector<std::string> events;
  void onSample(int param, bool ok) override {
    events.push_back("sample " + std::to_string(param) + (ok ? " ok" : " infeasible"));
  }
  void onMotion(std::size_t op, const StepOutcome& outcome) override {
    events.push_back("motion " + std::to_string(op) + (outcome.ok() ? " ok" : " failed"));
  }
  void onStep(std::size_t op, const StepOutcome& outcome) override {
    events.push_back("step " + std::to_string(op) + (outcome.ok() ? " ok" : " failed"));
  }
};

TEST(RefinementBookkeeping, SamplesAndIkChecksAreCountedAndObserved) {
  HookProblem problem;
  Recorder recorder;
  problem.setObserver(&recorder);
  Rng rng(1);
  EXPECT_TRUE(problem.sample(0, rng));
  problem.is_feasible = false;
  EXPECT_FALSE(problem.assign(0, {Eigen::VectorXd::Constant(1, 0.25)}));
  EXPECT_EQ(problem.stats().samples, 2u);
  EXPECT_EQ(problem.stats().ik_calls, 2u);
  EXPECT_EQ(problem.stats().ik_failures, 1u);
  EXPECT_TRUE(problem.parameters()[0].assigned);
  EXPECT_DOUBLE_EQ(problem.parameters()[0].value.values[0], 0.25);  // kept though infeasible
  EXPECT_EQ(recorder.events, (std::vector<std::string>{"sample 0 ok", "sample 0 infeasible"}));
}

TEST(RefinementBookkeeping, PlannerCallsAreCountedAndAReusedResultIsNot) {
  HookProblem problem;
  Recorder recorder;
  problem.setObserver(&recorder);
  problem.next_step.planner_calls = 2;
  problem.next_step.planner_time_s = 0.5;
  problem.next_step.straight_checks = 3;
  problem.next_step.collision_checks = 40;
  problem.next_step.outcome.kind = StepOutcome::Kind::MotionFailure;
  EXPECT_FALSE(problem.motionPlan(0).ok());
  problem.next_step.reused = true;  // the same inputs again: nothing new happened
  EXPECT_FALSE(problem.motionPlan(0).ok());
  problem.next_step = StepPlanning{};  // refused before any planner call
  problem.next_step.outcome.kind = StepOutcome::Kind::PreconditionViolation;
  EXPECT_FALSE(problem.motionPlan(0).ok());
  const RefinementStats& stats = problem.stats();
  EXPECT_EQ(stats.mp_calls, 2u);
  EXPECT_DOUBLE_EQ(stats.mp_time_s, 0.5);
  EXPECT_EQ(stats.straight_checks, 3u);
  EXPECT_EQ(stats.collision_checks, 40u);
  EXPECT_EQ(stats.mp_failures, 1u);
  EXPECT_EQ(stats.precondition_violations, 1u);
  // Only a real planner call is a motion event for learning; every step not reused is a
  // step event, after its motion event.
  EXPECT_EQ(recorder.events,
            (std::vector<std::string>{"motion 0 failed", "step 0 failed", "step 0 failed"}));
}

TEST(RefinementBookkeeping, AValueOfTheWrongDimensionOrOutsideItsBoundsIsAPluginError) {
  HookProblem problem;
  Rng rng(1);
  problem.next_value = Eigen::VectorXd::Constant(2, 0.5);
  try {
    problem.sample(0, rng);
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("dimension 2 for p0, expected 1"), std::string::npos)
        << e.what();
  }
  problem.next_value = Eigen::VectorXd::Constant(1, 1.5);
  try {
    problem.sample(0, rng);
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the bounds of p0"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(problem.stats().samples, 0u);  // neither was kept
  EXPECT_FALSE(problem.parameters()[0].assigned);
  problem.next_value = Eigen::VectorXd::Constant(1, 1.0);  // on the bound is inside
  EXPECT_TRUE(problem.sample(0, rng));
  problem.next_value = Eigen::VectorXd::Constant(1, std::nan(""));
  EXPECT_THROW(problem.sample(0, rng), PluginError);
}

TEST(Bounds, FirstOutsideNamesTheCoordinateAndANanIsNeverInside) {
  Bounds b{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)};
  EXPECT_EQ(b.firstOutside(Eigen::Vector3d(0.5, 1.0, 0.0)), -1);
  EXPECT_EQ(b.firstOutside(Eigen::Vector3d(0.5, 1.5, -2.0)), 1);
  EXPECT_EQ(b.firstOutside(Eigen::Vector3d(1.0 + 1e-12, 0, 0), 1e-9), -1);
  EXPECT_EQ(b.firstOutside(Eigen::Vector3d(0, 0, std::nan(""))), 2);
  EXPECT_TRUE(b.contains(Eigen::Vector3d(0, 0, 1)));
  EXPECT_FALSE(b.contains(Eigen::Vector2d(0, 0)));  // another dimension
  EXPECT_FALSE(b.contains(Eigen::Vector3d(0, 0, 1.01)));
  EXPECT_TRUE(b.contains(Eigen::Vector3d(0, 0, 1.01), 0.02));
}

}  // namespace
}  // namespace refinery
