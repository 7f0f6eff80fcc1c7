// The refiners on hand-made problems with known answers (fake_problem.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

#include "fake_problem.h"
#include "refinery/refinement/refiner.h"

namespace refinery {
namespace {

class Recorder : public RefinementObserver {
 public:
  void onSample(int param, bool feasible) override { samples.emplace_back(param, feasible); }
  void onMotion(std::size_t op, const StepOutcome& outcome) override {
    motions.emplace_back(op, outcome.ok());
  }
  void onResample(int param) override { resampled.push_back(param); }
  std::vector<std::pair<int, bool>> samples;
  std::vector<std::pair<int, bool>> motions;
  std::vector<int> resampled;
};

bool near(double a, double b) {
  return std::abs(a - b) < 1e-9;
}

TEST(Backtracking, FindsTheOnlyCombinationAfterTheKnownNumberOfAttempts) {
  FakeProblem problem(2);
  problem.is_feasible = [](int param, double v) { return param != 0 || v >= 0.3 - 1e-9; };
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(
      makeOp({0, 1}, [](const auto& v) { return near(v[0], 0.5) && near(v[1], 0.8); }));
  const RefinementResult result = refineBacktracking(problem, {1000}, Deadline::never());
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_TRUE(near(problem.current()[0], 0.5));
  EXPECT_TRUE(near(problem.current()[1], 0.8));
  // p0 = 0.3 and 0.4: op0 once, op1 for all nine p1; p0 = 0.5: op0, then op1 for 0.1..0.8.
  EXPECT_EQ(problem.stats().mp_calls, 2U * (1 + 9) + (1 + 8));
  EXPECT_EQ(problem.stats().iterations, problem.stats().mp_calls);
}

TEST(Backtracking, ExhaustsAnUnsolvableProblemAndReportsTheLastFailure) {
  FakeProblem problem(1);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({0}, [](const auto&) { return false; }));
  const RefinementResult result = refineBacktracking(problem, {1000}, Deadline::never());
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.status, RefinementResult::Status::Infeasible);
  ASSERT_TRUE(result.last_failure.has_value());
  EXPECT_EQ(result.last_failure->op, 1U);
  EXPECT_EQ(problem.stats().mp_calls, 18U);  // nine values, two operators each
}

TEST(Backtracking, StopsAtItsAttemptLimit) {
  FakeProblem problem(1);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return false; }));
  const RefinementResult result = refineBacktracking(problem, {4}, Deadline::never());
  EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
  EXPECT_EQ(problem.stats().mp_calls, 4U);
}

TEST(Backtracking, RefusesSamplersThatCannotEnumerate) {
  FakeProblem problem(1);
  problem.enumerable = false;
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  const RefinementResult result = refineBacktracking(problem, {10}, Deadline::never());
  EXPECT_EQ(result.status, RefinementResult::Status::Infeasible);
  EXPECT_NE(result.message.find("p0"), std::string::npos);
  EXPECT_EQ(problem.stats().mp_calls, 0U);
}

TEST(Randomized, InitialisesEveryParameterWithAFeasibleValue) {
  FakeProblem problem(3);
  problem.is_feasible = [](int, double v) { return v > 0.5; };
  problem.ops.push_back(makeOp({0, 1, 2}, [](const auto&) { return true; }));
  Rng rng(1);
  const RefinementResult result = refineRandomized(problem, {}, rng, Deadline::never());
  ASSERT_TRUE(result.solved);
  for (double v : problem.current()) EXPECT_GT(v, 0.5);
  EXPECT_EQ(problem.stats().iterations, 1U);
  EXPECT_EQ(problem.stats().resamples, 0U);
}

TEST(Randomized, MotionFailureResamplesOnlyTheFailingOperatorsParameters) {
  FakeProblem problem(3);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({1, 2}, [](const auto& v) { return v[1] > 0.9 && v[2] > 0.9; }));
  Recorder recorder;
  problem.setObserver(&recorder);
  Rng rng(7);
  const RefinementResult result = refineRandomized(problem, {5000, 50}, rng, Deadline::never());
  ASSERT_TRUE(result.solved);
  ASSERT_FALSE(recorder.resampled.empty());
  for (int p : recorder.resampled) EXPECT_TRUE(p == 1 || p == 2) << p;
  EXPECT_EQ(problem.stats().resamples, recorder.resampled.size());
  EXPECT_GT(problem.current()[1], 0.9);
}

TEST(Randomized, PreconditionViolationResamplesOnlyTheNamedParameters) {
  FakeProblem problem(3);
  FakeProblem::Op op = makeOp({0, 1, 2}, [](const auto&) { return true; });
  op.preconditions = [](const auto& v) { return v[2] < 0.2; };
  op.violated = {2};
  problem.ops.push_back(op);
  Recorder recorder;
  problem.setObserver(&recorder);
  Rng rng(3);
  const RefinementResult result = refineRandomized(problem, {5000, 50}, rng, Deadline::never());
  ASSERT_TRUE(result.solved);
  for (int p : recorder.resampled) EXPECT_EQ(p, 2);
}

TEST(Randomized, GivesUpAtTheIterationLimitWithTheLastFailure) {
  FakeProblem problem(2);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({1}, [](const auto&) { return false; }));
  Rng rng(2);
  const RefinementResult result = refineRandomized(problem, {25, 50}, rng, Deadline::never());
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
  ASSERT_TRUE(result.last_failure.has_value());
  EXPECT_EQ(result.last_failure->op, 1U);
  EXPECT_EQ(problem.stats().iterations, 25U);
  EXPECT_EQ(problem.stats().resamples, 25U);
}

// The return rule (return_after_repeats): op1 fails either way, its news "a" when p1 < 0.5
// and "b" otherwise; the first piece of news to come K times ends the refinement.
TEST(Randomized, ReturnsToTheTaskPlannerWhenTheSameNewsComesKTimes) {
  FakeProblem problem(2);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({1}, [](const auto&) { return false; }));
  RandomizedRefinementSettings settings;
  settings.max_iterations = 1000;
  settings.return_after_repeats = 4;
  std::map<std::string, int> seen;
  settings.news = [&](const RefinementFailure& failure) {
    EXPECT_EQ(failure.op, 1U);
    const std::string news = problem.current()[1] < 0.5 ? "a" : "b";
    ++seen[news];
    return news;
  };
  Rng rng(9);
  const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
  EXPECT_FALSE(result.solved);
  EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
  ASSERT_TRUE(result.last_failure.has_value());
  EXPECT_EQ(result.last_failure->op, 1U);
  // Stopped at the fourth "a" or the fourth "b", whichever came first, the other fewer.
  EXPECT_EQ(std::max(seen["a"], seen["b"]), 4);
  EXPECT_LT(std::min(seen["a"], seen["b"]), 4);
  EXPECT_EQ(problem.stats().iterations, static_cast<std::size_t>(seen["a"] + seen["b"]));
  // The last failure is the repeated one: its news is what the last call returned.
  const std::string last = problem.current()[1] < 0.5 ? "a" : "b";
  EXPECT_EQ(seen[last], 4);
}

TEST(Randomized, NoNewsNeverEndsARefinementEarly) {
  FakeProblem problem(1);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return false; }));
  RandomizedRefinementSettings settings;
  settings.max_iterations = 30;
  settings.return_after_repeats = 2;
  settings.news = [](const RefinementFailure&) { return std::string(); };
  Rng rng(1);
  const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
  EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
  EXPECT_EQ(problem.stats().iterations, 30U);
}

TEST(Randomized, TheReturnRuleSwitchedOffGivesAlgorithmOnesRunExactly) {
  auto run = [](std::size_t repeats) {
    FakeProblem problem(2);
    problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[0] + v[1] > 1.8; }));
    RandomizedRefinementSettings settings;
    settings.max_iterations = 5000;
    settings.return_after_repeats = repeats;
    settings.news = [](const RefinementFailure&) { return std::string("always the same"); };
    Rng rng(13);
    const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
    return std::make_tuple(result.solved, problem.current(), problem.stats().iterations);
  };
  FakeProblem plain(2);
  plain.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[0] + v[1] > 1.8; }));
  Rng rng(13);
  const bool solved = refineRandomized(plain, {5000, 50}, rng, Deadline::never()).solved;
  EXPECT_EQ(run(0), std::make_tuple(solved, plain.current(), plain.stats().iterations));
  EXPECT_TRUE(std::get<0>(run(0)));
  // Switched on, the same news ends it after three failures.
  EXPECT_EQ(std::get<2>(run(3)), 3U);
  EXPECT_FALSE(std::get<0>(run(3)));
}

TEST(Randomized, NamesTheNewsThatCameMostOftenWhenAskedTo) {
  auto run = [](bool most_frequent) {
    FakeProblem problem(1);
    problem.ops.push_back(makeOp({0}, [](const auto&) { return false; }));
    RandomizedRefinementSettings settings;
    settings.max_iterations = 200;
    settings.raise_most_frequent = most_frequent;
    std::map<std::string, int> seen;
    // "often" for 80% of the values, "rarely" for the rest, nothing for none.
    settings.news = [&](const RefinementFailure&) {
      const std::string news = problem.current()[0] < 0.8 ? "often" : "rarely";
      ++seen[news];
      return news;
    };
    Rng rng(21);
    const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
    EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
    EXPECT_EQ(problem.stats().iterations, 200U);  // the limit is unchanged
    return std::make_pair(result.most_frequent_news, seen);
  };
  const auto [named, seen] = run(true);
  EXPECT_GT(seen.at("often"), seen.at("rarely"));
  EXPECT_EQ(named, "often");
  EXPECT_EQ(run(false).first, "");  // Algorithm 1: the last failure alone
}

TEST(Randomized, FixedParametersAreNeverResampled) {
  FakeProblem problem(2);
  problem.parameters()[0].fixed = true;
  problem.parameters()[0].assigned = true;
  problem.parameters()[0].value.values = Eigen::VectorXd::Constant(1, 0.25);
  problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[1] > 0.8; }));
  Recorder recorder;
  problem.setObserver(&recorder);
  Rng rng(4);
  ASSERT_TRUE(refineRandomized(problem, {5000, 50}, rng, Deadline::never()).solved);
  EXPECT_DOUBLE_EQ(problem.current()[0], 0.25);
  for (const auto& [param, feasible] : recorder.samples) EXPECT_EQ(param, 1);
}

TEST(Randomized, SameSeedSameRefinement) {
  auto run = [](std::uint64_t seed) {
    FakeProblem problem(2);
    problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[0] + v[1] > 1.7; }));
    Rng rng(seed);
    refineRandomized(problem, {5000, 50}, rng, Deadline::never());
    return std::make_pair(problem.current(), problem.stats().resamples);
  };
  EXPECT_EQ(run(11), run(11));
  EXPECT_NE(run(11), run(12));
}

TEST(Randomized, TrainingModeResamplesAfterSuccessUntilTheBudgetIsSpent) {
  FakeProblem problem(2);
  problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[0] > 0.3; }));
  RandomizedRefinementSettings settings;
  settings.max_iterations = 1000;
  settings.continue_after_success = true;
  settings.max_resamples = 16;
  Rng rng(5);
  refineRandomized(problem, settings, rng, Deadline::never());
  EXPECT_EQ(problem.stats().resamples, 16U);
}

TEST(Randomized, ExpiredDeadlineIsATimeout) {
  FakeProblem problem(1);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return false; }));
  Rng rng(1);
  const auto result = refineRandomized(problem, {}, rng, Deadline::at(Deadline::Clock::now()));
  EXPECT_EQ(result.status, RefinementResult::Status::Timeout);
}

}  // namespace
}  // namespace refinery
