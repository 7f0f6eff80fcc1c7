// The trainer's bookkeeping on a hand-made RefinementProblem: every sample and every
// motion-planning outcome earns exactly the configured reward for the learnable sampler
// of the parameters concerned, and every ε resamples all learnable samplers are updated.
#include <gtest/gtest.h>

#include <functional>
#include <numeric>

#include "fake_learnable.h"
#include "plugin_support.h"
#include "refinery/learning/trainer.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "test_support.h"

namespace refinery {
namespace {

/// Parameters in [0, 1]: p0 (type "a", learnable), p1 (type "b", hand-coded), p2 (type
/// "a", fixed). op0 uses p0 and p2, op1 uses p0 and p1.
class TwoStepProblem : public RefinementProblem {
 public:
  explicit TwoStepProblem(std::map<std::string, ParameterSampler*> samplers)
      : samplers_(std::move(samplers)) {
    for (const char* type : {"a", "b", "a"}) {
      PlanParameter p;
      p.name = "p" + std::to_string(params_.size());
      p.type = type;
      p.bounds.lower = Eigen::VectorXd::Zero(1);
      p.bounds.upper = Eigen::VectorXd::Ones(1);
      params_.push_back(p);
    }
    params_[2].fixed = true;
    params_[2].assigned = true;
    params_[2].value.values = Eigen::VectorXd::Constant(1, 0.5);
  }
  std::size_t operatorCount() const override { return 2; }
  std::string operatorName(std::size_t op) const override {
    return "(op" + std::to_string(op) + ")";
  }
  std::vector<PlanParameter>& parameters() override { return params_; }
  const std::vector<PlanParameter>& parameters() const override { return params_; }
  std::vector<int> operatorParameters(std::size_t op) const override {
    return op == 0 ? std::vector<int>{0, 2} : std::vector<int>{0, 1};
  }
  bool canEnumerate(int) const override { return false; }
  std::vector<ParameterValue> enumerate(int) const override { return {}; }

 protected:
  ParameterValue draw(int param, Rng& rng) override {
    SampleContext context;
    context.bounds = params_[param].bounds;
    return samplers_.at(params_[param].type)->sample(context, rng);
  }
  bool feasible(int param) override { return params_[param].value.values[0] > 0.3; }  // "IK"
  StepPlanning planStep(std::size_t op) override {
    StepPlanning planned;
    planned.planner_calls = 1;
    const double v = params_[op == 0 ? 0 : 1].value.values[0];
    if (v < 0.6) planned.outcome.kind = StepOutcome::Kind::MotionFailure;
    // op1 refused before any call, as a straight piece in collision is.
    if (refuse_op1 && op == 1 && v < 0.6) {
      planned.planner_calls = 0;
      planned.outcome.kind = StepOutcome::Kind::PreconditionViolation;
    }
    return planned;
  }

 public:
  bool refuse_op1 = false;

 private:
  std::map<std::string, ParameterSampler*> samplers_;
  std::vector<PlanParameter> params_;
};

/// What happened, recorded independently of the learner's bookkeeping.
class Recording : public EpisodeLearner {
 public:
  using EpisodeLearner::EpisodeLearner;
  void onSample(int param, bool ok) override {
    events.push_back({'s', param, ok});
    EpisodeLearner::onSample(param, ok);
  }
  void onMotion(std::size_t op, const StepOutcome& outcome) override {
    events.push_back({'m', static_cast<int>(op), outcome.ok()});
    EpisodeLearner::onMotion(op, outcome);
  }
  void onStep(std::size_t op, const StepOutcome& outcome) override {
    events.push_back({'t', static_cast<int>(op), outcome.ok()});
    EpisodeLearner::onStep(op, outcome);
  }
  void onResample(int param) override {
    events.push_back({'r', param, true});
    EpisodeLearner::onResample(param);
  }
  struct Event {
    char kind;
    int index;
    bool ok;
  };
  std::vector<Event> events;
};

TrainingSettings oddSettings() {
  TrainingSettings t;
  t.samples_per_problem = 12;
  t.episode_length = 5;
  t.step_size = 0.25;
  t.rewards = {-2.0, 7.0, -11.0, 13.0};  // distinct, so that a mix-up shows
  return t;
}

TEST(TrainerBookkeeping, EveryEventEarnsItsRewardAndEpisodesHaveEpsilonResamples) {
  test::FakeLearnable learnable;
  test::FakePlain plain;
  const std::map<std::string, ParameterSampler*> samplers{{"a", &learnable}, {"b", &plain}};
  TwoStepProblem problem(samplers);
  const TrainingSettings settings = oddSettings();
  Recording learner(samplers, settings);
  learner.beginProblem(0);
  Rng rng(42);
  const RefinementStats stats = trainOnProblem(problem, learner, settings, rng, Deadline::never());

  // The expected rewards of sampler "a", from the recorded events alone.
  std::vector<double> expected;
  std::vector<std::vector<double>> expected_episodes(1);
  // Per episode: planner calls, and whether the last operator was planned fine (valid).
  std::vector<std::size_t> expected_calls(1, 0);
  std::vector<bool> expected_valid(1, false);
  int resamples_in_episode = 0;
  for (const auto& e : learner.events) {
    if (e.kind == 's' && e.index == 0) expected.push_back(e.ok ? 7.0 : -2.0);
    if (e.kind == 'm') expected.push_back(e.ok ? 13.0 : -11.0);  // p0 is in both operators
    if (e.kind == 'm') ++expected_calls.back();
    if (e.kind == 't' && e.index == 1 && e.ok) expected_valid.back() = true;
    if (e.kind == 'r') {
      if (resamples_in_episode == settings.episode_length) {
        expected_episodes.emplace_back();
        expected_calls.push_back(0);
        expected_valid.push_back(false);
        resamples_in_episode = 0;
      }
      ++resamples_in_episode;
    }
    if ((e.kind == 's' && e.index == 0) || e.kind == 'm')
      expected_episodes.back().push_back(expected.back());
  }
  EXPECT_EQ(learnable.rewards, expected);
  EXPECT_EQ(stats.resamples, 12u);
  EXPECT_EQ(learner.resamples(), 12u);
  // 12 resamples, ε = 5: episodes of 5, 5 and 2 resamples, one update each.
  ASSERT_EQ(learner.episodes().size(), 3u);
  EXPECT_EQ(learner.episodes()[0].resamples, 5u);
  EXPECT_EQ(learner.episodes()[1].resamples, 5u);
  EXPECT_EQ(learner.episodes()[2].resamples, 2u);
  EXPECT_EQ(learnable.episodes, expected_episodes);
  ASSERT_EQ(expected_calls.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(learner.episodes()[i].mp_calls, expected_calls[i]) << "episode " << i;
    EXPECT_EQ(learner.episodes()[i].valid, expected_valid[i]) << "episode " << i;
  }
  EXPECT_EQ(learnable.steps, std::vector<double>(3, 0.25));
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& rewards = learnable.episodes[i];
    EXPECT_DOUBLE_EQ(learner.episodes()[i].reward,
                     std::accumulate(rewards.begin(), rewards.end(), 0.0));
  }
  EXPECT_DOUBLE_EQ(learner.totalReward(), std::accumulate(expected.begin(), expected.end(), 0.0));
}

/// Type "b" always at its upper bound, where op1 succeeds.
class FakeHigh final : public ParameterSampler {
 public:
  ParameterValue sample(const SampleContext& context, Rng&) override {
    return {context.bounds.upper};
  }
};

TEST(TrainerBookkeeping, AnEpisodeIsValidWhenItsPlanRefinedCompletely) {
  test::FakeLearnable learnable;
  FakeHigh high;
  const std::map<std::string, ParameterSampler*> samplers{{"a", &learnable}, {"b", &high}};
  TwoStepProblem problem(samplers);
  TrainingSettings settings = oddSettings();
  settings.samples_per_problem = 40;
  Recording learner(samplers, settings);
  learner.beginProblem(0);
  Rng rng(3);
  trainOnProblem(problem, learner, settings, rng, Deadline::never());
  // Valid exactly in the episodes where the last operator was planned fine.
  std::vector<bool> expected(1, false);
  int in_episode = 0;
  for (const auto& e : learner.events) {
    if (e.kind == 't' && e.index == 1 && e.ok) expected.back() = true;
    if (e.kind == 'r' && in_episode++ == settings.episode_length) {
      expected.push_back(false);
      in_episode = 1;
    }
  }
  ASSERT_EQ(learner.episodes().size(), expected.size());
  std::size_t valid = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(learner.episodes()[i].valid, expected[i]) << "episode " << i;
    valid += expected[i] ? 1 : 0;
  }
  // Training goes on after a valid refinement, so some episodes are and some need not be.
  EXPECT_GT(valid, 0u);
}

TEST(TrainerBookkeeping, RewardViolationsGivesTheMotionFailureToAStepRefusedBeforeAnyCall) {
  for (const bool on : {false, true}) {
    test::FakeLearnable learnable;
    test::FakePlain plain;  // p1 = 0.5: op1 always refused
    const std::map<std::string, ParameterSampler*> samplers{{"a", &learnable}, {"b", &plain}};
    TwoStepProblem problem(samplers);
    problem.refuse_op1 = true;
    TrainingSettings settings = oddSettings();
    settings.reward_violations = on;
    Recording learner(samplers, settings);
    learner.beginProblem(0);
    Rng rng(42);
    trainOnProblem(problem, learner, settings, rng, Deadline::never());
    std::vector<double> expected;
    int refusals = 0;
    for (std::size_t i = 0; i < learner.events.size(); ++i) {
      const auto& e = learner.events[i];
      if (e.kind == 's' && e.index == 0) expected.push_back(e.ok ? 7.0 : -2.0);
      if (e.kind == 'm') expected.push_back(e.ok ? 13.0 : -11.0);
      // A refused op1 is told by onStep alone, no onMotion before it.
      if (e.kind == 't' && e.index == 1 && !e.ok) {
        ASSERT_TRUE(i == 0 || learner.events[i - 1].kind != 'm');
        ++refusals;
        if (on) expected.push_back(-11.0);
      }
    }
    EXPECT_GT(refusals, 0);
    EXPECT_EQ(learnable.rewards, expected) << "reward_violations " << on;
  }
}

TEST(TrainerBookkeeping, EvaluationGivesRewardsButNeverUpdates) {
  test::FakeLearnable learnable;
  test::FakePlain plain;
  const std::map<std::string, ParameterSampler*> samplers{{"a", &learnable}, {"b", &plain}};
  TwoStepProblem problem(samplers);
  const TrainingSettings settings = oddSettings();
  EpisodeLearner learner(samplers, settings, /*learn=*/false);
  Rng rng(7);
  trainOnProblem(problem, learner, settings, rng, Deadline::never());
  EXPECT_FALSE(learnable.rewards.empty());
  EXPECT_TRUE(learnable.steps.empty());
  EXPECT_EQ(learner.updates(), 0u);
  EXPECT_EQ(learner.episodes().size(), 3u);
}

TEST(TrainerBookkeeping, ASamplerServingTwoTypesIsUpdatedOncePerEpisode) {
  test::FakeLearnable learnable;
  const std::map<std::string, ParameterSampler*> samplers{{"a", &learnable}, {"b", &learnable}};
  TwoStepProblem problem(samplers);
  const TrainingSettings settings = oddSettings();
  EpisodeLearner learner(samplers, settings);
  ASSERT_EQ(learner.learnables().size(), 1u);
  Rng rng(3);
  trainOnProblem(problem, learner, settings, rng, Deadline::never());
  EXPECT_EQ(learnable.steps.size(), learner.episodes().size());
}

TEST(TrainerBookkeeping, WithABaselineEachRewardLosesTheMeanOfThoseBefore) {
  test::FakeLearnable plain_run;
  test::FakeLearnable baseline_run;
  TrainingSettings settings = oddSettings();
  std::vector<double> raw;
  for (test::FakeLearnable* sampler : {&plain_run, &baseline_run}) {
    settings.reward_baseline = sampler == &baseline_run;
    test::FakePlain plain;
    const std::map<std::string, ParameterSampler*> samplers{{"a", sampler}, {"b", &plain}};
    TwoStepProblem problem(samplers);
    EpisodeLearner learner(samplers, settings);
    Rng rng(11);  // the same draws: the same events in both runs
    trainOnProblem(problem, learner, settings, rng, Deadline::never());
  }
  const auto& r = plain_run.rewards;
  ASSERT_EQ(baseline_run.rewards.size(), r.size());
  ASSERT_GT(r.size(), 3u);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_DOUBLE_EQ(baseline_run.rewards[i], i == 0 ? 0.0 : r[i] - sum / static_cast<double>(i))
        << i;
    sum += r[i];
  }
}

TEST(Trainer, RefusesAConfigWithoutALearnableSampler) {
  const RunConfig config =
      RunConfig::load(test::sourceDir() / "examples/pick_place/scenario1.yaml");
  PluginLoader loader(test::buildTreePlugins());
  Pipeline session(config, loader);
  try {
    Trainer trainer(session);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scenario1.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("learnable"), std::string::npos) << message;
    EXPECT_NE(message.find("grasp_pose (baseline)"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace refinery
