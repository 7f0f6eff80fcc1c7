#pragma once
// A LearnableSampler that records what the trainer tells it: every reward, and the rewards
// and step size of every update.
#include <vector>

#include "refinery/error.h"
#include "refinery/parameter_sampler.h"

namespace refinery::test {

class FakeLearnable final : public LearnableSampler {
 public:
  ParameterValue sample(const SampleContext& context, Rng& rng) override {
    ParameterValue v;
    v.values = Eigen::VectorXd(context.bounds.dimension());
    for (int i = 0; i < v.values.size(); ++i)
      v.values[i] = rng.uniform(context.bounds.lower[i], context.bounds.upper[i]);
    return v;
  }
  void observe(double reward) override {
    rewards.push_back(reward);
    pending.push_back(reward);
  }
  void update(double step_size) override {
    steps.push_back(step_size);
    episodes.push_back(pending);
    pending.clear();
  }
  double logDensity(const SampleContext&, const Eigen::VectorXd&) const override { return 0.0; }
  YAML::Node save() const override {
    YAML::Node node;
    node["features"].push_back("fake");
    node["theta"]["t"].push_back(static_cast<double>(rewards.size()));
    return node;
  }
  void load(const YAML::Node& weights, const std::string& source) override {
    if (weights["features"][0].as<std::string>() != "fake")
      throw ConfigError(source + ": features differ: the file has '" +
                        weights["features"][0].as<std::string>() + "', the config 'fake'");
    loaded = weights;
  }

  std::vector<double> rewards;
  std::vector<double> pending;
  std::vector<std::vector<double>> episodes;
  std::vector<double> steps;
  YAML::Node loaded;
};

/// A sampler that is not learnable.
class FakePlain final : public ParameterSampler {
 public:
  ParameterValue sample(const SampleContext& context, Rng&) override {
    return {0.5 * (context.bounds.lower + context.bounds.upper)};
  }
};

}  // namespace refinery::test
