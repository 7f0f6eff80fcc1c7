// The training loop of Chitnis et al. 2016, Sec. V-B, over a pipeline's problem generator.
#include "refinery/learning/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "refinery/error.h"
#include "refinery/pipeline.h"
#include "warm_start.h"

namespace refinery {

namespace {

double meanReward(const std::vector<EpisodeRecord>& episodes, std::size_t from, std::size_t to) {
  if (to <= from) return 0.0;
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += episodes[i].reward;
  return sum / static_cast<double>(to - from);
}

constexpr std::size_t kRecentEpisodes = 10;

}  // namespace

double firstQuarterMeanReward(const std::vector<EpisodeRecord>& episodes) {
  const std::size_t quarter = std::max<std::size_t>(1, episodes.size() / 4);
  return meanReward(episodes, 0, std::min(quarter, episodes.size()));
}

double lastQuarterMeanReward(const std::vector<EpisodeRecord>& episodes) {
  const std::size_t quarter = std::max<std::size_t>(1, episodes.size() / 4);
  return meanReward(episodes, episodes.size() - std::min(quarter, episodes.size()),
                    episodes.size());
}

double TrainingResult::firstQuarterMeanReward() const {
  return refinery::firstQuarterMeanReward(episodes);
}

double TrainingResult::lastQuarterMeanReward() const {
  return refinery::lastQuarterMeanReward(episodes);
}

Trainer::Trainer(Pipeline& pipeline) : pipeline_(pipeline) {
  std::string configured;
  for (const auto& [key, sampler] : pipeline_.samplersByKey()) {
    if (auto* learnable = dynamic_cast<LearnableSampler*>(sampler)) by_key_[key] = learnable;
    const auto spec = pipeline_.config().samplers.find(key);
    configured +=
        (configured.empty() ? "" : ", ") + key +
        (spec != pipeline_.config().samplers.end() ? " (" + spec->second.plugin + ")" : "");
  }
  if (by_key_.empty()) {
    throw ConfigError(pipeline_.config().file.string() +
                      ": plugins.samplers: training needs at least one learnable sampler (a "
                      "sampler plugin that is a LearnableSampler); the config has " +
                      (configured.empty() ? std::string("none") : configured));
  }
}

std::uint64_t Trainer::problemSeed(std::uint64_t seed, int index) {
  return Rng(seed).fork("training problem").fork(static_cast<std::uint64_t>(index)).next();
}

std::map<std::string, YAML::Node> Trainer::saveAll() const {
  std::map<std::string, YAML::Node> saved;
  for (const auto& [key, sampler] : by_key_) saved[key] = sampler->save();
  return saved;
}

TrainingResult Trainer::train(std::uint64_t seed, Deadline deadline,
                              const ProgressCallback& progress, int snapshots) {
  const auto t0 = std::chrono::steady_clock::now();
  const TrainingSettings& settings = pipeline_.config().training;
  const int n = settings.problems;
  TrainingResult result;
  result.weights.config = pipeline_.config().file.string();
  result.weights.seed = seed;
  result.weights.training = settings;

  if (settings.warm_start.enabled) {
    WarmStartReport warm = warmStart(pipeline_, seed, deadline);
    result.warm_start_problems = warm.problems;
    result.warm_start_examples = warm.examples;
    result.warm_start_fits = std::move(warm.fits);
  }

  // Snapshot after these numbers of problems, evenly spread (always 0 and N; 0 is after
  // the warm start).
  std::set<int> snapshot_at{0, n};
  const int parts = std::max(1, snapshots - 1);
  for (int k = 1; k < parts; ++k)
    snapshot_at.insert(static_cast<int>(std::lround(1.0 * k * n / parts)));
  std::size_t episodes_at_snapshot = 0;
  result.weights.history.push_back(WeightsSnapshot{0, 0.0, saveAll()});

  EpisodeLearner learner(pipeline_.samplers(), settings);
  RunOptions options;
  options.training_resamples = static_cast<std::size_t>(settings.samples_per_problem);
  for (int i = 0; i < n; ++i) {
    if (deadline.expired()) {
      result.timed_out = true;
      break;
    }
    learner.beginProblem(i);
    const std::uint64_t problem_seed = problemSeed(seed, i);
    const std::unique_ptr<DomainProblem> problem = pipeline_.problem(problem_seed);
    const RunOutcome outcome = pipeline_.run(*problem, problem_seed, deadline, &learner, options);
    learner.endEpisode();
    result.stats.add(outcome.all_refinements);
    result.problems_done = i + 1;

    const auto& episodes = learner.episodes();
    if (snapshot_at.count(i + 1)) {
      result.weights.history.push_back(WeightsSnapshot{
          i + 1, meanReward(episodes, episodes_at_snapshot, episodes.size()), saveAll()});
      episodes_at_snapshot = episodes.size();
    }
    if (progress) {
      TrainingProgress p;
      p.problems_done = i + 1;
      p.problems_total = n;
      p.resamples = learner.resamples();
      const std::size_t from = episodes.size() - std::min(kRecentEpisodes, episodes.size());
      p.recent_episodes = static_cast<int>(episodes.size() - from);
      p.recent_mean_reward = meanReward(episodes, from, episodes.size());
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      progress(p);
    }
  }
  // Stopped early: the weights reached are the last snapshot.
  if (result.weights.history.back().problems_done != result.problems_done) {
    const auto& episodes = learner.episodes();
    result.weights.history.push_back(
        WeightsSnapshot{result.problems_done,
                        meanReward(episodes, episodes_at_snapshot, episodes.size()), saveAll()});
  }
  result.weights.samplers = saveAll();
  if (pipeline_.config().refinement.learnedRules() && !result.timed_out)
    fitRules(seed, deadline, result);
  result.episodes = learner.episodes();
  result.updates = learner.updates();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

void Trainer::loadAll(const std::map<std::string, YAML::Node>& saved, const std::string& source) {
  for (const auto& [key, sampler] : by_key_) sampler->load(saved.at(key), source);
}

std::uint64_t Trainer::ruleProblemSeed(std::uint64_t seed, int index) {
  return Rng(seed).fork("rule problem").fork(static_cast<std::uint64_t>(index)).next();
}

void Trainer::fitRules(std::uint64_t seed, Deadline deadline, TrainingResult& result) {
  // Whole runs with the trained samplers and the fixed rules: every refinement of them,
  // the failed ones before a replan too, is a trace. The samplers' state is restored
  // afterwards (to the weights train() just saved), as after evaluate().
  std::vector<RefinementTrace> traces;
  RunOptions options;
  options.fixed_rules = true;
  options.traces = &traces;
  const int n = pipeline_.config().training.rule_problems;
  for (int i = 0; i < n; ++i) {
    if (deadline.expired()) {
      result.timed_out = true;
      break;
    }
    const std::uint64_t problem_seed = ruleProblemSeed(seed, i);
    const std::unique_ptr<DomainProblem> problem = pipeline_.problem(problem_seed);
    pipeline_.run(*problem, problem_seed, deadline, nullptr, options);
    result.rule_problems_done = i + 1;
  }
  loadAll(result.weights.samplers, "the trained weights");
  result.weights.rules = fitRefinementRules(traces);
}

double Trainer::evaluate(std::uint64_t seed, int problems, Deadline deadline) {
  const TrainingSettings& settings = pipeline_.config().training;
  // The samplers collect their episode's samples and rewards as they go; without update()
  // that would leak into the next training episode, so they are reloaded afterwards.
  const std::map<std::string, YAML::Node> saved = saveAll();
  EpisodeLearner learner(pipeline_.samplers(), settings, /*learn=*/false);
  RunOptions options;
  options.training_resamples = static_cast<std::size_t>(settings.samples_per_problem);
  for (int i = 0; i < problems && !deadline.expired(); ++i) {
    learner.beginProblem(i);
    const std::uint64_t problem_seed = problemSeed(seed, i);
    const std::unique_ptr<DomainProblem> problem = pipeline_.problem(problem_seed);
    pipeline_.run(*problem, problem_seed, deadline, &learner, options);
    learner.endEpisode();
  }
  loadAll(saved, "the weights before evaluation");
  return learner.rewardCount() == 0
             ? 0.0
             : learner.totalReward() / static_cast<double>(learner.rewardCount());
}

}  // namespace refinery
