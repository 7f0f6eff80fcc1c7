#pragma once
/// @file
/// Training of learnable samplers by policy gradient (Chitnis et al. 2016, Sec. V-B).
///
/// EpisodeLearner is the bookkeeping: as a RefinementObserver it turns every sample and
/// every motion-planning outcome into a reward (Sec. V-A) for the learnable sampler(s)
/// of the parameters concerned, and every `episode_length` resamples it ends an episode:
/// update(step_size) on every learnable sampler. Trainer runs it over N problems drawn from
/// the pipeline's problem generator (its domain's), each refined by randomized refinement with at
/// most L resamples that goes on after a valid refinement.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "refinery/deadline.h"
#include "refinery/learning/weights_file.h"
#include "refinery/parameter_sampler.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/run_config.h"

namespace refinery {

class Pipeline;

/// One episode: ε resamples (fewer when a problem ended before) and what they earned.
struct EpisodeRecord {
  int problem = 0;            ///< index of the training problem
  double reward = 0.0;        ///< R(xi): the sum of every reward given during the episode
  std::size_t rewards = 0;    ///< how many rewards were given
  std::size_t resamples = 0;  ///< resamples in the episode
  std::size_t mp_calls = 0;   ///< motion-planner calls in the episode
  /// Whether every step of the plan was refined at some point of the episode (the curve
  /// of `refinery train --plot`'s solve rate).
  bool valid = false;
};

/// Mean R(xi) of the first and of the last quarter of `episodes` (at least one episode;
/// 0 when there are none).
double firstQuarterMeanReward(const std::vector<EpisodeRecord>& episodes);
double lastQuarterMeanReward(const std::vector<EpisodeRecord>& episodes);

/// The bookkeeping of rewards and episodes (testable on hand-made RefinementProblems).
class EpisodeLearner : public RefinementObserver {
 public:
  /// `samplers`: the sampler of each parameter type; those that are LearnableSampler get
  /// rewards and updates, the others are ignored. With `learn` false no update() is made
  /// (evaluation of fixed weights with the same bookkeeping).
  EpisodeLearner(const std::map<std::string, ParameterSampler*>& samplers,
                 const TrainingSettings& settings, bool learn = true);

  /// Starts problem number `problem` (for the records).
  void beginProblem(int problem);
  /// Ends the current episode if it has any resample or reward (end of a problem).
  void endEpisode();

  void onStart(const RefinementProblem& problem) override;
  void onSample(int param, bool ik_feasible) override;
  void onMotion(std::size_t op, const StepOutcome& outcome) override;
  void onStep(std::size_t op, const StepOutcome& outcome) override;
  void onResample(int param) override;

  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  /// Every distinct learnable sampler, in a fixed order.
  const std::vector<LearnableSampler*>& learnables() const { return learnables_; }
  std::size_t resamples() const { return total_resamples_; }
  std::size_t updates() const { return updates_; }
  /// Sum of every reward given, and how many (mean reward per reward event).
  double totalReward() const { return total_reward_; }
  std::size_t rewardCount() const { return total_rewards_; }

 private:
  void give(int param, double reward);
  /// The motion reward to every non-fixed parameter of operator `op`.
  void giveOperator(std::size_t op, double reward);

  struct Baseline {
    double sum = 0.0;
    std::size_t count = 0;
  };
  std::map<std::string, LearnableSampler*> by_type_;
  std::map<const LearnableSampler*, Baseline> baselines_;  ///< with settings.reward_baseline
  std::vector<LearnableSampler*> learnables_;
  TrainingSettings settings_;
  bool learn_;
  const RefinementProblem* problem_ = nullptr;
  bool planner_called_ = false;  ///< onMotion was told for the step onStep tells next
  EpisodeRecord current_;
  std::vector<EpisodeRecord> episodes_;
  std::size_t total_resamples_ = 0;
  std::size_t updates_ = 0;
  double total_reward_ = 0.0;
  std::size_t total_rewards_ = 0;
};

/// Randomized refinement of one problem for training: at most `settings.samples_per_problem`
/// resamples, going on after a valid refinement; then ends the episode.
RefinementStats trainOnProblem(RefinementProblem& problem, EpisodeLearner& learner,
                               const TrainingSettings& settings, Rng& rng, Deadline deadline);

/// What training has done so far (for a progress bar).
struct TrainingProgress {
  int problems_done = 0;
  int problems_total = 0;
  std::size_t resamples = 0;
  double recent_mean_reward = 0.0;  ///< mean R(xi) of the last few episodes
  int recent_episodes = 0;          ///< how many that is (0: none yet)
  double elapsed_s = 0.0;
};

struct TrainingResult {
  int problems_done = 0;
  bool timed_out = false;  ///< the deadline stopped training before N problems
  std::vector<EpisodeRecord> episodes;
  RefinementStats stats;  ///< summed over every problem
  std::size_t updates = 0;
  double wall_time_s = 0.0;
  /// The weights, final, and snapshots (problems_done 0, a few in between, N).
  WeightsFile weights;
  /// training.warm_start: the problems refined with the reference sampler, the contexts
  /// fitted, and one line per parameter type on the fit (empty without a warm start).
  int warm_start_problems = 0;
  std::size_t warm_start_examples = 0;
  std::vector<std::string> warm_start_fits;
  /// With learned refinement rules: the problems run to fit them (weights.rules).
  int rule_problems_done = 0;
  /// Mean R(xi) of the first and the last quarter of the episodes.
  double firstQuarterMeanReward() const;
  double lastQuarterMeanReward() const;
};

class Trainer {
 public:
  using ProgressCallback = std::function<void(const TrainingProgress&)>;

  /// Throws ConfigError (naming the config file) when no sampler of the pipeline is
  /// learnable.
  explicit Trainer(Pipeline& pipeline);

  /// Trains the samplers from the weights they have now (those of the config's `weights:`
  /// file when the pipeline loaded one; `refinery train` starts from theta = 0), or from
  /// the fit of training.warm_start when the config has one (warm_start.h), on N
  /// problems (the config's training settings) whose seeds are derived from
  /// `seed` (Rng(seed).fork("training problem").fork(i)). `snapshots`: how many history
  /// snapshots in all (at least the initial and the final weights). With a learned
  /// refinement rule in the config, the rules are fitted afterwards (fitRules).
  TrainingResult train(std::uint64_t seed, Deadline deadline,
                       const ProgressCallback& progress = nullptr, int snapshots = 5);

  /// The same bookkeeping without updates, on `problems` problems with seeds derived from
  /// `seed`: the mean reward per reward event with the current weights (held-out
  /// evaluation). The samplers' weights are as before afterwards (reloaded, which also
  /// drops the samples and rewards they collected).
  double evaluate(std::uint64_t seed, int problems, Deadline deadline);

  /// The seed of training problem `index` for training seed `seed`.
  static std::uint64_t problemSeed(std::uint64_t seed, int index);
  /// The seed of the rules' fitting problem `index` (Rng(seed).fork("rule problem")...).
  static std::uint64_t ruleProblemSeed(std::uint64_t seed, int index);

 private:
  /// With a learned refinement rule in the config: training.rule_problems runs with the
  /// fixed rules, their refinements fitted (rule_fit.h) into result.weights.rules.
  void fitRules(std::uint64_t seed, Deadline deadline, TrainingResult& result);

  std::map<std::string, YAML::Node> saveAll() const;
  /// The inverse of saveAll(): every learnable sampler back to `saved` (which also drops
  /// the samples and rewards it collected since); `source` names them in errors.
  void loadAll(const std::map<std::string, YAML::Node>& saved, const std::string& source);

  Pipeline& pipeline_;
  std::map<std::string, LearnableSampler*> by_key_;
};

}  // namespace refinery
