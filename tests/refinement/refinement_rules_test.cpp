// The learned refinement rules (refinement_rules.h, learning/rule_fit.h) on hand-made
// problems and traces with known answers: when a stalled refinement returns, which
// parameter the resample rule picks, what the fit makes of traces, and that the iteration
// hook changes nothing.
#include <gtest/gtest.h>

#include <tuple>

#include "fake_problem.h"
#include "refinery/error.h"
#include "refinery/learning/rule_fit.h"
#include "refinery/refinement/refiner.h"

namespace refinery {
namespace {

// op0 works when p0 > 0.5, op1 never: the furthest step reached grows once (to op1) and
// then never again.
FakeProblem stuckAtTheSecondStep() {
  FakeProblem problem(2);
  problem.ops.push_back(makeOp({0}, [](const auto& v) { return v[0] > 0.5; }));
  problem.ops.push_back(makeOp({1}, [](const auto&) { return false; }));
  return problem;
}

TEST(ReturnRule, ReturnsAtTheFirstIterationThatStalledKTimes) {
  FakeProblem problem = stuckAtTheSecondStep();
  RandomizedRefinementSettings settings;
  settings.max_iterations = 1000;
  settings.return_after_stall = 6;
  std::vector<RefinementIteration> seen;
  settings.on_iteration = [&](const RefinementIteration& it) { seen.push_back(it); };
  Rng rng(4);
  const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
  EXPECT_FALSE(result.solved);
  EXPECT_TRUE(result.stalled);
  EXPECT_EQ(result.status, RefinementResult::Status::IterationLimit);
  EXPECT_NE(result.message.find("no iteration got past (op1) in 6 iterations"), std::string::npos)
      << result.message;
  // The stall as the test counts it from the steps reached: it returned the first time
  // it reached 6, and only then.
  ASSERT_EQ(seen.size(), problem.stats().iterations);
  std::size_t furthest = 0, stalled = 0;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (i == 0 || seen[i].failed_op > furthest) {
      furthest = seen[i].failed_op;
      stalled = 0;
    } else {
      ++stalled;
    }
    EXPECT_EQ(seen[i].stalled, stalled) << "iteration " << i;
    EXPECT_EQ(seen[i].stalled >= 6 && seen[i].failed_op == 1, i + 1 == seen.size());
  }
  EXPECT_EQ(seen.back().resampled, -1);  // it returned instead of resampling
  EXPECT_EQ(seen.back().mp_calls, problem.stats().mp_calls);
}

TEST(ReturnRule, ProgressStartsTheCountAgain) {
  // op1 works for p1 > 0.7 and op2 never: reaching op2 is progress, after which op1's
  // failures (back to op1) are stalls too.
  FakeProblem problem(3);
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({1}, [](const auto& v) { return v[1] > 0.7; }));
  problem.ops.push_back(makeOp({2}, [](const auto&) { return false; }));
  RandomizedRefinementSettings settings;
  settings.max_iterations = 1000;
  settings.return_after_stall = 4;
  std::vector<RefinementIteration> seen;
  settings.on_iteration = [&](const RefinementIteration& it) { seen.push_back(it); };
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    seen.clear();
    FakeProblem copy = problem;
    Rng rng(seed);
    ASSERT_TRUE(refineRandomized(copy, settings, rng, Deadline::never()).stalled);
    std::size_t furthest = 0;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (i > 0 && seen[i].failed_op > furthest) {
        EXPECT_EQ(seen[i].stalled, 0U);
      }
      furthest = std::max(furthest, seen[i].failed_op);
    }
    EXPECT_EQ(seen.back().stalled, 4U);
  }
}

TEST(ReturnRule, OffOrHookedTheRefinementIsAlgorithmOnesExactly) {
  auto run = [](bool hook) {
    FakeProblem problem(2);
    problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[0] + v[1] > 1.7; }));
    RandomizedRefinementSettings settings;
    settings.max_iterations = 5000;
    std::size_t told = 0;
    if (hook) settings.on_iteration = [&](const RefinementIteration&) { ++told; };
    Rng rng(21);
    const RefinementResult result = refineRandomized(problem, settings, rng, Deadline::never());
    if (hook) {
      EXPECT_EQ(told, problem.stats().iterations);
    }
    return std::make_tuple(result.solved, problem.current(), problem.stats().iterations,
                           problem.stats().mp_calls);
  };
  const auto plain = run(false);
  EXPECT_TRUE(std::get<0>(plain));
  EXPECT_GT(std::get<2>(plain), 3U);
  EXPECT_EQ(run(true), plain);
}

TEST(ResampleRule, ClassesNameTheKindTheTypeAndWhereTheParameterComesFrom) {
  FakeProblem problem(3);
  problem.parameters()[0].type = "base";
  problem.parameters()[1].type = "grasp";
  problem.parameters()[2].type = "putdown";
  problem.ops.push_back(makeOp({0}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({0, 1}, [](const auto&) { return true; }));
  problem.ops.push_back(makeOp({2}, [](const auto&) { return true; }));
  RefinementFailure at1{1, {}};
  at1.outcome.kind = StepOutcome::Kind::MotionFailure;
  EXPECT_EQ(resampleClass(problem, at1, 0), "motion_failure/base/earlier");
  EXPECT_EQ(resampleClass(problem, at1, 1), "motion_failure/grasp/own");
  at1.outcome.kind = StepOutcome::Kind::PreconditionViolation;
  EXPECT_EQ(resampleClass(problem, at1, 2), "precondition_violation/putdown/later");
}

TEST(ResampleRule, PicksEachCandidateInProportionToItsClassRate) {
  // op0 uses p0 (type a) and p1 (type b) and works only for p1 > 0.98.
  auto run = [](const RefinementRules* rules) {
    FakeProblem problem(2);
    problem.parameters()[0].type = "a";
    problem.parameters()[1].type = "b";
    problem.ops.push_back(makeOp({0, 1}, [](const auto& v) { return v[1] > 0.98; }));
    RandomizedRefinementSettings settings;
    settings.max_iterations = 400;
    settings.resample_rules = rules;
    std::size_t ones = 0, resamples = 0;
    settings.on_iteration = [&](const RefinementIteration& it) {
      if (it.resampled < 0) return;
      ++resamples;
      if (it.resampled == 1) ++ones;
    };
    Rng rng(5);
    refineRandomized(problem, settings, rng, Deadline::never());
    return std::make_pair(ones, resamples);
  };
  RefinementRules rules;
  rules.refinements = 1;
  rules.resample["motion_failure/a/own"] = {98, 0};   // rate 1/100
  rules.resample["motion_failure/b/own"] = {98, 98};  // rate 99/100
  const auto [learned_ones, learned_total] = run(&rules);
  ASSERT_GT(learned_total, 20U);
  EXPECT_GT(static_cast<double>(learned_ones) / learned_total, 0.9);
  const auto [uniform_ones, uniform_total] = run(nullptr);
  ASSERT_GT(uniform_total, 20U);
  EXPECT_NEAR(static_cast<double>(uniform_ones) / uniform_total, 0.5, 0.2);
}

// A trace of `failed` steps reached (operators = 2; 2 means solved), one MP call each.
RefinementTrace trace(const std::vector<std::size_t>& failed) {
  RefinementTrace t;
  t.operators = 2;
  std::size_t furthest = 0, stalled = 0;
  for (std::size_t i = 0; i < failed.size(); ++i) {
    RefinementIteration it;
    it.failed_op = failed[i];
    if (i == 0 || failed[i] > furthest) {
      furthest = failed[i];
      stalled = 0;
    } else {
      ++stalled;
    }
    it.stalled = stalled;
    it.mp_calls = i + 1;
    t.iterations.push_back(it);
  }
  t.solved = !failed.empty() && failed.back() == 2;
  return t;
}

TEST(RuleFit, ThePatienceIsTheCheapestPerSolutionAndOnlyIfCheaperThanTheFixedLimit) {
  const std::vector<RefinementTrace> traces{
      trace({0, 1, 2}),                       // solves at once: 3 calls
      trace({0, 0, 0, 0, 0, 0, 0, 0, 0, 0}),  // stuck: 10 calls, never solves
      trace({0, 0, 1, 2}),                    // one stall, then solves: 4 calls
  };
  // Fixed limit: (3 + 10 + 4) / 2. K = 1 also stops the third: (3 + 2 + 2) / 1.
  // K = 2: (3 + 3 + 4) / 2. K = 3: (3 + 4 + 4) / 2. K = 5: (3 + 6 + 4) / 2.
  EXPECT_DOUBLE_EQ(*callsPerSolution(traces, 0), 8.5);
  EXPECT_DOUBLE_EQ(*callsPerSolution(traces, 1), 7.0);
  EXPECT_DOUBLE_EQ(*callsPerSolution(traces, 2), 5.0);
  EXPECT_DOUBLE_EQ(*callsPerSolution(traces, 3), 5.5);
  const RefinementRules rules = fitRefinementRules(traces, {1, 2, 3, 5});
  EXPECT_EQ(rules.stall_patience, 2U);
  EXPECT_EQ(rules.refinements, 3);
  EXPECT_DOUBLE_EQ(rules.patience_costs.at(5), 6.5);
  EXPECT_EQ(rules.patience_costs.size(), 5U);
  // Without a stuck refinement no early return is cheaper: the fixed limit stays.
  EXPECT_EQ(fitRefinementRules({traces[0], traces[2]}, {1, 2, 3, 5}).stall_patience, 0U);
  // Nothing solved: no cost at all, no patience.
  EXPECT_FALSE(callsPerSolution({traces[1]}, 0).has_value());
  EXPECT_EQ(fitRefinementRules({traces[1]}).stall_patience, 0U);
}

TEST(RuleFit, AResampleResolvedWhenTheNextIterationGetsFurther) {
  RefinementTrace t = trace({0, 0, 1, 1, 2});
  const char* classes[] = {"x", "y", "x", "y"};
  for (int i = 0; i < 4; ++i) {
    t.iterations[i].resampled = 0;
    t.iterations[i].resample_class = classes[i];
  }
  const RefinementRules rules = fitRefinementRules({t});
  // x: 0 -> 0 (no), 1 -> 1 (no); y: 0 -> 1 (yes), 1 -> 2 (yes).
  EXPECT_EQ(rules.resample.at("x").tries, 2U);
  EXPECT_EQ(rules.resample.at("x").resolved, 0U);
  EXPECT_EQ(rules.resample.at("y").tries, 2U);
  EXPECT_EQ(rules.resample.at("y").resolved, 2U);
  EXPECT_DOUBLE_EQ(rules.resample.at("y").rate(), 0.75);
}

TEST(RuleFit, RulesRoundTripThroughYamlAndBadOnesNameTheKey) {
  RefinementRules rules;
  rules.stall_patience = 8;
  rules.refinements = 41;
  rules.patience_costs = {{0, 16.375}, {8, 9.5}};
  rules.resample["motion_failure/base_pose/earlier"] = {40, 12};
  const RefinementRules back = RefinementRules::fromYaml(rules.toYaml(), "w.yaml");
  EXPECT_EQ(back.stall_patience, 8U);
  EXPECT_EQ(back.refinements, 41);
  EXPECT_EQ(back.patience_costs, rules.patience_costs);
  EXPECT_EQ(back.resample.at("motion_failure/base_pose/earlier").resolved, 12U);
  YAML::Node bad = rules.toYaml();
  bad["resample"]["motion_failure/base_pose/earlier"][1] = 50;  // more resolved than tried
  try {
    RefinementRules::fromYaml(bad, "w.yaml");
    FAIL() << "accepted resolved > tries";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("w.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("refinement_rules.resample"), std::string::npos)
        << e.what();
  }
  YAML::Node unknown = rules.toYaml();
  unknown["patience"] = 3;
  EXPECT_THROW(RefinementRules::fromYaml(unknown, "w.yaml"), ConfigError);
}

}  // namespace
}  // namespace refinery
