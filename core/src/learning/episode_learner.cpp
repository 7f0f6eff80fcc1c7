// Reward and episode bookkeeping of training (Chitnis et al. 2016, Sec. V-A and V-B).
#include <algorithm>

#include "refinery/learning/trainer.h"
#include "refinery/refinement/refiner.h"

namespace refinery {

EpisodeLearner::EpisodeLearner(const std::map<std::string, ParameterSampler*>& samplers,
                               const TrainingSettings& settings, bool learn)
    : settings_(settings), learn_(learn) {
  for (const auto& [type, sampler] : samplers) {
    auto* learnable = dynamic_cast<LearnableSampler*>(sampler);
    if (learnable == nullptr) continue;
    by_type_[type] = learnable;
    // One sampler may serve several types (grasp_pose_left and _right): update it once.
    if (std::find(learnables_.begin(), learnables_.end(), learnable) == learnables_.end())
      learnables_.push_back(learnable);
  }
}

void EpisodeLearner::beginProblem(int problem) {
  endEpisode();
  current_ = EpisodeRecord{};
  current_.problem = problem;
}

void EpisodeLearner::endEpisode() {
  if (current_.resamples == 0 && current_.rewards == 0) return;
  if (learn_) {
    for (LearnableSampler* sampler : learnables_) sampler->update(settings_.step_size);
    ++updates_;
  }
  episodes_.push_back(current_);
  const int problem = current_.problem;
  current_ = EpisodeRecord{};
  current_.problem = problem;
}

void EpisodeLearner::onStart(const RefinementProblem& problem) {
  problem_ = &problem;
}

void EpisodeLearner::give(int param, double reward) {
  if (problem_ == nullptr) return;
  const auto& params = problem_->parameters();
  if (param < 0 || static_cast<std::size_t>(param) >= params.size()) return;
  const auto it = by_type_.find(params[param].type);
  if (it == by_type_.end()) return;  // a hand-coded sampler: nothing learns from it
  if (settings_.reward_baseline) {
    Baseline& b = baselines_[it->second];
    it->second->observe(b.count == 0 ? 0.0 : reward - b.sum / static_cast<double>(b.count));
    b.sum += reward;
    ++b.count;
  } else {
    it->second->observe(reward);
  }
  current_.reward += reward;
  ++current_.rewards;
  total_reward_ += reward;
  ++total_rewards_;
}

void EpisodeLearner::onSample(int param, bool ik_feasible) {
  give(param, ik_feasible ? settings_.rewards.ik_feasible : settings_.rewards.ik_infeasible);
}

void EpisodeLearner::onMotion(std::size_t op, const StepOutcome& outcome) {
  if (problem_ == nullptr) return;
  ++current_.mp_calls;
  planner_called_ = true;
  giveOperator(op,
               outcome.ok() ? settings_.rewards.motion_success : settings_.rewards.motion_failure);
}

void EpisodeLearner::giveOperator(std::size_t op, double reward) {
  const auto& params = problem_->parameters();
  for (int p : problem_->operatorParameters(op)) {
    if (p >= 0 && static_cast<std::size_t>(p) < params.size() && !params[p].fixed) give(p, reward);
  }
}

void EpisodeLearner::onStep(std::size_t op, const StepOutcome& outcome) {
  // Steps are planned in order and a pass stops at its first failure: the last step
  // planned and fine means the whole plan is.
  if (problem_ != nullptr && outcome.ok() && op + 1 == problem_->operatorCount())
    current_.valid = true;
  // A step refused before any planner call earned nothing in onMotion.
  if (problem_ != nullptr && settings_.reward_violations && !planner_called_ &&
      outcome.kind == StepOutcome::Kind::PreconditionViolation)
    giveOperator(op, settings_.rewards.motion_failure);
  planner_called_ = false;
}

void EpisodeLearner::onResample(int /*param*/) {
  // The episode of the previous ε resamples ends with the consequences of its last one
  // (its samples and the motion planning after it), so it closes here, at the next one.
  if (current_.resamples >= static_cast<std::size_t>(settings_.episode_length)) endEpisode();
  ++current_.resamples;
  ++total_resamples_;
}

RefinementStats trainOnProblem(RefinementProblem& problem, EpisodeLearner& learner,
                               const TrainingSettings& settings, Rng& rng, Deadline deadline) {
  RefinementObserver* previous = problem.observer();
  problem.setObserver(&learner);
  RandomizedRefinementSettings refine;
  refine.continue_after_success = true;
  refine.max_resamples = static_cast<std::size_t>(settings.samples_per_problem);
  refine.max_iterations = refine.max_resamples + 1;
  refineRandomized(problem, refine, rng, deadline);
  learner.endEpisode();
  problem.setObserver(previous);
  return problem.stats();
}

}  // namespace refinery
