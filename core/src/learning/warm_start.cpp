// The warm start of training: refine with the reference sampler, record its values in every
// context a learnable parameter is sampled in, fit theta to them.
#include "warm_start.h"

#include <map>
#include <memory>
#include <set>

#include "refinery/error.h"
#include "refinery/pipeline.h"

namespace refinery {

namespace {

/// Samples as the reference does, and hands the learnable sampler the reference's values
/// in each context it is asked in.
class ReferenceRecorder final : public ParameterSampler {
 public:
  ReferenceRecorder(ParameterSampler& reference, LearnableSampler& learner, int draws, Rng rng,
                    std::size_t& examples)
      : reference_(reference), learner_(learner), draws_(draws), rng_(rng), examples_(examples) {}

  ParameterValue sample(const SampleContext& context, Rng& rng) override {
    std::vector<Eigen::VectorXd> values;
    if (reference_.canEnumerate()) {
      for (auto& value : reference_.enumerate(context)) values.push_back(std::move(value.values));
    } else {
      for (int i = 0; i < draws_; ++i) values.push_back(reference_.sample(context, rng_).values);
    }
    learner_.addReference(context, values, rng_);
    ++examples_;
    return reference_.sample(context, rng);
  }

 private:
  ParameterSampler& reference_;
  LearnableSampler& learner_;
  int draws_;
  Rng rng_;
  std::size_t& examples_;
};

}  // namespace

WarmStartReport warmStart(Pipeline& pipeline, std::uint64_t seed, Deadline deadline) {
  const TrainingSettings& settings = pipeline.config().training;
  const WarmStartSettings& warm = settings.warm_start;
  const PluginPtr<ParameterSampler> reference = pipeline.makeSampler(warm.sampler);
  WarmStartReport report;

  std::vector<std::unique_ptr<ReferenceRecorder>> recorders;
  std::set<LearnableSampler*> learnables;
  RunOptions options;
  options.training_resamples = static_cast<std::size_t>(settings.samples_per_problem);
  const Rng rng = Rng(seed).fork("warm start");
  for (const auto& [type, sampler] : pipeline.samplers()) {
    auto* learnable = dynamic_cast<LearnableSampler*>(sampler);
    if (learnable == nullptr) continue;
    learnables.insert(learnable);
    recorders.push_back(std::make_unique<ReferenceRecorder>(*reference, *learnable, warm.draws,
                                                            rng.fork(type), report.examples));
    options.sampler_overrides[type] = recorders.back().get();
  }
  for (int i = 0; i < warm.problems && !deadline.expired(); ++i) {
    const std::uint64_t problem_seed =
        Rng(seed).fork("warm start problem").fork(static_cast<std::uint64_t>(i)).next();
    const std::unique_ptr<DomainProblem> problem = pipeline.problem(problem_seed);
    pipeline.run(*problem, problem_seed, deadline, nullptr, options);
    report.problems = i + 1;
  }
  if (report.examples == 0) {
    throw Error(pipeline.config().file.string() +
                ": training.warm_start: the reference sampler was never asked for a value of a "
                "learnable parameter in " +
                std::to_string(report.problems) + " problems; nothing to fit");
  }
  for (LearnableSampler* learnable : learnables) {
    for (auto& line : learnable->fitReference(warm.l2)) report.fits.push_back(std::move(line));
  }
  return report;
}

}  // namespace refinery
