// The policy-gradient estimate of the learned sampler, averaged over many episodes, matches
// the analytic gradient of η(θ) = E_q[r]: ∇η = Cov_q(f, r) for q ∝ exp(θ·f), computed here
// by numerical integration on a 1-D problem with known features and a known reward.
#include <gtest/gtest.h>

#include <iostream>

#include "learning_support.h"

namespace refinery::learned {
namespace {

using testing::integrate;
using testing::lineContext;
using testing::makeLearned;
using testing::vec;

// IK-feasible-like reward: +3 right of 0.6, -1 left of it.
double reward(double x) {
  return x > 0.6 ? 3.0 : -1.0;
}

/// Cov_q(f, r) by Simpson integration, split at the reward's jump.
Eigen::VectorXd analyticGradient(const LearnedSampler& sampler, const SampleContext& context,
                                 const Eigen::VectorXd& theta) {
  const FeatureContext fc = makeFeatureContext(context);
  const auto f = [&](double x) { return sampler.settings().features.evaluate(fc, vec({x})); };
  const auto weight = [&](double x) { return std::exp(theta.dot(f(x))); };
  const auto both = [&](const std::function<double(double)>& g) {
    return integrate(g, 0.0, 0.6) + integrate(g, 0.6, 1.0);
  };
  const double z = both(weight);
  const double mean_r = both([&](double x) { return weight(x) * reward(x); }) / z;
  Eigen::VectorXd gradient(theta.size());
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    const double mean_f = both([&](double x) { return weight(x) * f(x)[k]; }) / z;
    const double mean_fr = both([&](double x) { return weight(x) * f(x)[k] * reward(x); }) / z;
    gradient[k] = mean_fr - mean_f * mean_r;
  }
  return gradient;
}

struct Estimate {
  Eigen::VectorXd mean;
  Eigen::VectorXd standard_error;
};

/// The mean and standard error of the per-episode update (step size 1) over `episodes`
/// episodes of `length` samples, θ restored after each.
Estimate estimateGradient(LearnedSampler& sampler, const SampleContext& context,
                          const Eigen::VectorXd& theta, int episodes, int length, Rng& rng) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(theta.size());
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(theta.size());
  for (int e = 0; e < episodes; ++e) {
    sampler.setTheta(context.type, theta);
    for (int i = 0; i < length; ++i) {
      const double x = sampler.sample(context, rng).values[0];
      sampler.observe(reward(x));
    }
    sampler.update(1.0);
    const Eigen::VectorXd g = *sampler.theta(context.type) - theta;
    sum += g;
    sum_sq += g.cwiseProduct(g);
  }
  Estimate out;
  out.mean = sum / episodes;
  const Eigen::VectorXd variance = sum_sq / episodes - out.mean.cwiseProduct(out.mean);
  out.standard_error = (variance / episodes).cwiseSqrt();
  return out;
}

void expectMatches(const Estimate& estimate, const Eigen::VectorXd& analytic) {
  std::cout << "estimate " << estimate.mean.transpose() << " +- "
            << estimate.standard_error.transpose() << "; analytic " << analytic.transpose() << "\n";
  // The test must be able to tell: the noise is far below the gradient's size.
  ASSERT_LT(estimate.standard_error.maxCoeff(), 0.1 * analytic.norm())
      << "estimate too noisy: " << estimate.standard_error.transpose();
  for (Eigen::Index k = 0; k < analytic.size(); ++k) {
    // 4 standard errors (all components together fail by chance with p < 1e-3), plus 2% of
    // the gradient's norm for the chains' finite burn-in.
    EXPECT_NEAR(estimate.mean[k], analytic[k],
                4.0 * estimate.standard_error[k] + 0.02 * analytic.norm())
        << "component " << k << ": estimate " << estimate.mean.transpose() << " analytic "
        << analytic.transpose();
  }
}

constexpr const char* kSettings =
    "{features: [target_distance, {rbf: {k: 2}}], metropolis: {burn_in: 60, thin: 3}, "
    "expectation_samples: 16}";

TEST(LearnedGradient, EpisodeEstimateMatchesCovarianceOfFeaturesAndRewardAwayFromZero) {
  auto sampler = makeLearned(kSettings);
  const SampleContext context = lineContext();
  const Eigen::VectorXd theta = vec({1.5, -1.0, 0.8});
  const Eigen::VectorXd analytic = analyticGradient(*sampler, context, theta);
  Rng rng(2024);
  expectMatches(estimateGradient(*sampler, context, theta, 3000, 4, rng), analytic);
}

TEST(LearnedGradient, EpisodeEstimateMatchesAtZeroWhereSamplesAreUniform) {
  auto sampler = makeLearned(kSettings);
  const SampleContext context = lineContext();
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(3);
  const Eigen::VectorXd analytic = analyticGradient(*sampler, context, theta);
  Rng rng(7);
  expectMatches(estimateGradient(*sampler, context, theta, 3000, 4, rng), analytic);
}

TEST(LearnedGradient, UpdateFollowsTheFormulaForEachTypeSeparately) {
  // θ ← θ + α (R/ε) Σ_i (f(x_i) − E_q[f]), with R and ε per type.
  auto sampler = makeLearned("{features: [target_distance]}");
  SampleContext a = lineContext(0.0, 1.0, "a");
  SampleContext b = lineContext(0.0, 1.0, "b");
  Rng rng(3);
  Eigen::VectorXd sum_a = Eigen::VectorXd::Zero(1);
  sampler->sample(a, rng);
  sum_a += sampler->lastDeviation();
  sampler->observe(2.0);
  sampler->sample(b, rng);
  const Eigen::VectorXd dev_b = sampler->lastDeviation();
  sampler->observe(-1.0);
  sampler->observe(-0.5);
  sampler->sample(a, rng);
  sum_a += sampler->lastDeviation();
  sampler->observe(4.0);
  sampler->update(0.1);
  EXPECT_NEAR((*sampler->theta("a"))[0], 0.1 * (6.0 / 2.0) * sum_a[0], 1e-12);
  EXPECT_NEAR((*sampler->theta("b"))[0], 0.1 * (-1.5 / 1.0) * dev_b[0], 1e-12);
  // The episode is cleared: another update without samples changes nothing.
  const double before = (*sampler->theta("a"))[0];
  sampler->update(0.1);
  EXPECT_EQ((*sampler->theta("a"))[0], before);
  EXPECT_NE(before, 0.0);
}

}  // namespace
}  // namespace refinery::learned
