#pragma once
// A minimal LearnableSampler, only for running the SDK's learnable-sampler checks in-tree
// until a real learned plugin lands: per parameter type a weight vector theta, features
// f(x) = x scaled to [-1, 1] per dimension, q(x) proportional to exp(theta . f(x)) on the
// bounds (independent truncated exponentials, sampled by inverting their CDF), and a
// REINFORCE step theta += alpha * mean(reward * (f(x) - E_theta[f])).

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "refinery/error.h"
#include "refinery/parameter_sampler.h"

namespace refinery::test {

class ToyLearnableSampler final : public LearnableSampler {
 public:
  ParameterValue sample(const SampleContext& context, Rng& rng) override {
    const Eigen::VectorXd& t = theta(context);
    Eigen::VectorXd y(t.size());
    for (Eigen::Index i = 0; i < t.size(); ++i) {
      const double u = rng.uniform01();
      y[i] = std::abs(t[i]) < 1e-9
                 ? 2.0 * u - 1.0
                 : std::log(std::exp(-t[i]) + u * (std::exp(t[i]) - std::exp(-t[i]))) / t[i];
    }
    y = y.cwiseMax(-1.0).cwiseMin(1.0);
    const Bounds& b = context.bounds;
    pending_.push_back({context.type, y - expectedFeatures(t), 0.0, false});
    return ParameterValue{b.lower + (y.array() + 1.0).matrix().cwiseProduct(b.upper - b.lower) / 2};
  }
  void observe(double reward) override {
    if (pending_.empty() || pending_.back().observed) return;
    pending_.back().reward = reward;
    pending_.back().observed = true;
  }
  void update(double step_size) override {
    std::map<std::string, std::pair<Eigen::VectorXd, int>> sums;
    for (const auto& p : pending_) {
      if (!p.observed) continue;
      auto& [sum, n] =
          sums.try_emplace(p.type, Eigen::VectorXd::Zero(p.score.size()), 0).first->second;
      sum += p.reward * p.score;
      ++n;
    }
    for (auto& [type, sum_n] : sums) theta_[type] += step_size * sum_n.first / sum_n.second;
    pending_.clear();
  }
  double logDensity(const SampleContext& context, const Eigen::VectorXd& x) const override {
    const Bounds& b = context.bounds;
    const Eigen::VectorXd y = (2.0 * (x - b.lower).cwiseQuotient(b.upper - b.lower)).array() - 1.0;
    const auto found = theta_.find(context.type);
    return found == theta_.end() ? 0.0 : found->second.dot(y);
  }
  YAML::Node save() const override {
    YAML::Node out;
    out["features"].push_back("scaled_value");
    out["theta"] = YAML::Node(YAML::NodeType::Map);
    for (const auto& [type, t] : theta_) {
      for (Eigen::Index i = 0; i < t.size(); ++i) out["theta"][type].push_back(t[i]);
    }
    return out;
  }
  void load(const YAML::Node& weights, const std::string& source) override {
    const auto features = weights["features"].as<std::vector<std::string>>();
    if (features != std::vector<std::string>{"scaled_value"})
      throw ConfigError(source + ": the weights' features differ from [scaled_value]");
    theta_.clear();
    for (const auto& entry : weights["theta"]) {
      const auto values = entry.second.as<std::vector<double>>();
      theta_[entry.first.as<std::string>()] = Eigen::Map<const Eigen::VectorXd>(
          values.data(), static_cast<Eigen::Index>(values.size()));
    }
  }

 private:
  struct Pending {
    std::string type;
    Eigen::VectorXd score;  // grad_theta log q(x) = f(x) - E_theta[f]
    double reward;
    bool observed;
  };
  const Eigen::VectorXd& theta(const SampleContext& context) {
    return theta_.try_emplace(context.type, Eigen::VectorXd::Zero(context.bounds.dimension()))
        .first->second;
  }
  // E[y] of density proportional to exp(t y) on [-1, 1]: coth(t) - 1/t (0 at t = 0).
  static Eigen::VectorXd expectedFeatures(const Eigen::VectorXd& t) {
    Eigen::VectorXd e(t.size());
    for (Eigen::Index i = 0; i < t.size(); ++i)
      e[i] = std::abs(t[i]) < 1e-6 ? t[i] / 3.0 : 1.0 / std::tanh(t[i]) - 1.0 / t[i];
    return e;
  }
  std::map<std::string, Eigen::VectorXd> theta_;
  std::vector<Pending> pending_;
};

}  // namespace refinery::test
