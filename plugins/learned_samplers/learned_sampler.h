#pragma once
/// @file
/// The `learned` sampler: q(s, p, x) ∝ exp(θ_typeᵀ f(s, p, x)) over the parameter's bounds
/// (Chitnis et al. 2016, Sec. V), one θ per parameter type, θ = 0 (uniform) until trained or
/// loaded.

#include <map>
#include <string>

#include "learned_settings.h"
#include "reference_fit.h"
#include "refinery/parameter_sampler.h"

namespace refinery::learned {

class LearnedSampler final : public LearnableSampler {
 public:
  explicit LearnedSampler(LearnedSettings settings);

  /// θ == 0: a uniform value, E_q[f] from `expectation_samples` uniform values. Otherwise a
  /// Metropolis chain's state after burn_in steps, and E_q[f] from a second, independent
  /// chain (burn_in steps, then one state every `thin` steps): a chain continued from x
  /// would correlate E_q[f] with f(x) and bias the gradient estimate toward zero.
  ParameterValue sample(const SampleContext& context, Rng& rng) override;
  void observe(double reward) override;
  void update(double step_size) override;
  double logDensity(const SampleContext& context, const Eigen::VectorXd& x) const override;
  YAML::Node save() const override;
  void load(const YAML::Node& weights, const std::string& source) override;
  /// Keeps the mean of f over `values` and f at `kReferencePoints` uniform points of the
  /// bounds, which estimate the normaliser in fitReference().
  void addReference(const SampleContext& context, const std::vector<Eigen::VectorXd>& values,
                    Rng& rng) override;
  /// Newton's method on the mean log-likelihood (reference_fit.h).
  std::vector<std::string> fitReference(double l2) override;

  static constexpr int kReferencePoints = 512;

  const LearnedSettings& settings() const { return settings_; }
  /// θ of a type (null when it has none yet: zero).
  const Eigen::VectorXd* theta(const std::string& type) const;
  void setTheta(const std::string& type, Eigen::VectorXd theta);
  /// f(x) − E_q[f] of the most recent sample (tests).
  const Eigen::VectorXd& lastDeviation() const { return last_deviation_; }

 private:
  struct Episode {
    Eigen::VectorXd deviation_sum;  ///< Σ_i (f(x_i) − E_q[f])
    int samples = 0;                ///< ε
    double reward = 0.0;            ///< R(ξ)
  };
  /// θ of `type` for values of `dimension` coordinates (zeros inserted when new); throws
  /// ConfigError naming the weights file when a loaded θ has the wrong length.
  const Eigen::VectorXd& thetaFor(const std::string& type, int dimension);
  void checkLength(const std::string& type, const Eigen::VectorXd& theta, int dimension) const;

  LearnedSettings settings_;
  std::map<std::string, Eigen::VectorXd> theta_;
  std::map<std::string, Episode> episode_;
  std::string last_type_;
  Eigen::VectorXd last_deviation_;
  std::string source_;  ///< where θ was loaded from ("" when not loaded)
  std::map<std::string, std::vector<ReferenceExample>> references_;
};

}  // namespace refinery::learned
