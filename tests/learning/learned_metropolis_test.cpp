// Metropolis samples of the learned sampler follow the exp-linear target (Kolmogorov-Smirnov
// and chi-square tests at significance 0.001 with fixed seeds), θ = 0 gives exactly uniform
// values, reflection keeps proposals inside, and a seed reproduces everything.
#include <gtest/gtest.h>

#include "learning_support.h"
#include "metropolis.h"

namespace refinery::learned {
namespace {

using testing::integrate;
using testing::ksCritical001;
using testing::ksStatistic;
using testing::lineContext;
using testing::makeLearned;
using testing::vec;

std::vector<double> drawLine(LearnedSampler& sampler, const SampleContext& context, int n,
                             std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd x = sampler.sample(context, rng).values;
    EXPECT_TRUE(context.bounds.contains(x));
    out.push_back(x[0]);
  }
  return out;
}

/// The CDF of q ∝ exp(logDensity) on [0, 1], tabulated by Simpson integration.
std::function<double(double)> tabulatedCdf(const LearnedSampler& sampler,
                                           const SampleContext& context) {
  const int cells = 1000;
  std::vector<double> table(cells + 1, 0.0);
  const auto w = [&](double x) { return std::exp(sampler.logDensity(context, vec({x}))); };
  for (int i = 1; i <= cells; ++i)
    table[i] = table[i - 1] + integrate(w, (i - 1.0) / cells, double(i) / cells, 8);
  for (double& v : table) v /= table.back();
  return [table](double x) {
    const double s = std::clamp(x, 0.0, 1.0) * cells;
    const int i = std::min(static_cast<int>(s), cells - 1);
    return table[i] + (s - i) * (table[i + 1] - table[i]);
  };
}

TEST(LearnedMetropolis, SamplesPassKolmogorovSmirnovAgainstTheExponentialTarget) {
  // f = target_distance = x on [0, 1]; q ∝ exp(3x), F(x) = (e^{3x} - 1) / (e^3 - 1).
  auto sampler = makeLearned("{features: [target_distance]}");
  const SampleContext context = lineContext();
  sampler->setTheta("t", vec({3.0}));
  const auto cdf = [](double x) { return std::expm1(3.0 * x) / std::expm1(3.0); };
  const int n = 1500;
  const auto samples = drawLine(*sampler, context, n, 99);
  EXPECT_LT(ksStatistic(samples, cdf), ksCritical001(n));
  // The test has power: the same samples are far from uniform.
  EXPECT_GT(ksStatistic(samples, [](double x) { return x; }), 3.0 * ksCritical001(n));
}

TEST(LearnedMetropolis, WithoutBurnInTheChainWouldFailTheSameTest) {
  // burn_in 0 returns the chain's uniform start: the test above must reject it.
  auto sampler = makeLearned("{features: [target_distance], metropolis: {burn_in: 0}}");
  const SampleContext context = lineContext();
  sampler->setTheta("t", vec({3.0}));
  const auto cdf = [](double x) { return std::expm1(3.0 * x) / std::expm1(3.0); };
  const int n = 1500;
  EXPECT_GT(ksStatistic(drawLine(*sampler, context, n, 99), cdf), ksCritical001(n));
}

TEST(LearnedMetropolis, SamplesPassKolmogorovSmirnovAgainstAMultimodalRbfTarget) {
  auto sampler = makeLearned("{features: [{rbf: {k: 3, width: 0.6}}]}");
  const SampleContext context = lineContext();
  sampler->setTheta("t", vec({2.5, -3.0, 2.0}));
  const auto cdf = tabulatedCdf(*sampler, context);
  const int n = 1500;
  const auto samples = drawLine(*sampler, context, n, 5);
  EXPECT_LT(ksStatistic(samples, cdf), ksCritical001(n));
  EXPECT_GT(ksStatistic(samples, [](double x) { return x; }), ksCritical001(n));
}

TEST(LearnedMetropolis, TwoDimensionalSamplesPassChiSquareOnBins) {
  // q ∝ exp(-2 |x| / √2) on [-1, 1]²; 4 x 4 bins, probabilities by a 400 x 400 midpoint rule.
  auto sampler = makeLearned("{features: [target_distance]}");
  SampleContext context;
  context.type = "base_pose";
  context.bounds.lower = Eigen::Vector2d(-1.0, -1.0);
  context.bounds.upper = Eigen::Vector2d(1.0, 1.0);
  sampler->setTheta("base_pose", vec({-2.0}));
  const int bins = 4;
  const auto bin = [&](double v) {
    return std::min(bins - 1, static_cast<int>((v + 1.0) / 2.0 * bins));
  };
  std::vector<double> p(bins * bins, 0.0);
  const int grid = 400;
  for (int i = 0; i < grid; ++i) {
    for (int j = 0; j < grid; ++j) {
      const Eigen::Vector2d x(-1.0 + (i + 0.5) * 2.0 / grid, -1.0 + (j + 0.5) * 2.0 / grid);
      p[bin(x[0]) * bins + bin(x[1])] += std::exp(sampler->logDensity(context, x));
    }
  }
  double total = 0.0;
  for (double v : p) total += v;
  std::vector<int> counts(bins * bins, 0);
  const int n = 2000;
  Rng rng(17);
  for (int s = 0; s < n; ++s) {
    const Eigen::VectorXd x = sampler->sample(context, rng).values;
    ASSERT_TRUE(context.bounds.contains(x));
    ++counts[bin(x[0]) * bins + bin(x[1])];
  }
  double chi2 = 0.0;
  double chi2_uniform = 0.0;
  for (int k = 0; k < bins * bins; ++k) {
    const double expected = n * p[k] / total;
    chi2 += (counts[k] - expected) * (counts[k] - expected) / expected;
    const double flat = double(n) / (bins * bins);
    chi2_uniform += (counts[k] - flat) * (counts[k] - flat) / flat;
  }
  const double critical = 37.70;  // chi-square, 15 degrees of freedom, significance 0.001
  EXPECT_LT(chi2, critical);
  EXPECT_GT(chi2_uniform, critical);  // and the target is clearly not uniform
}

TEST(LearnedMetropolis, ZeroThetaDrawsExactlyOneUniformValuePerAxisFirst) {
  auto sampler = makeLearned("{}");
  const SampleContext context = testing::cubeContext();
  Rng rng(123);
  Rng copy(123);
  const Eigen::VectorXd x = sampler->sample(context, rng).values;
  for (int a = 0; a < 3; ++a)
    EXPECT_EQ(x[a], copy.uniform(context.bounds.lower[a], context.bounds.upper[a]));
}

TEST(LearnedMetropolis, ZeroThetaIsUniformOnEveryAxis) {
  auto sampler = makeLearned("{}");
  const SampleContext context = testing::cubeContext();
  Rng rng(8);
  const int n = 1500;
  std::vector<std::vector<double>> axes(3);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd x = sampler->sample(context, rng).values;
    for (int a = 0; a < 3; ++a) axes[a].push_back(x[a]);
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(ksStatistic(axes[a], [](double v) { return (v + 0.15) / 0.3; }), ksCritical001(n))
        << "axis " << a;
  }
}

TEST(LearnedMetropolis, ReflectionFoldsAnyStepBackIntoTheBounds) {
  Bounds bounds;
  bounds.lower = Eigen::Vector3d(0.0, -1.0, 2.0);
  bounds.upper = Eigen::Vector3d(1.0, 1.0, 2.0);  // the last axis has zero width
  Eigen::VectorXd x = Eigen::Vector3d(1.25, -3.5, 7.0);
  reflectInto(bounds, x);
  EXPECT_NEAR(x[0], 0.75, 1e-12);  // 0.25 beyond the top
  EXPECT_NEAR(x[1], 0.5, 1e-12);   // 2.5 below -1: to 1.5 beyond, folded twice
  EXPECT_EQ(x[2], 2.0);
  Eigen::VectorXd inside = Eigen::Vector3d(0.3, 0.2, 2.0);
  const Eigen::VectorXd before = inside;
  reflectInto(bounds, inside);
  EXPECT_EQ(inside, before);
}

TEST(LearnedMetropolis, SameSeedSameValuesAndWeightsDifferentSeedDifferentValues) {
  const auto run = [](std::uint64_t seed) {
    auto sampler = makeLearned("{features: [target_distance, {rbf: {k: 2}}]}");
    const SampleContext context = testing::cubeContext();
    Rng rng(seed);
    std::vector<Eigen::VectorXd> values;
    for (int episode = 0; episode < 5; ++episode) {
      for (int i = 0; i < 4; ++i) {
        values.push_back(sampler->sample(context, rng).values);
        sampler->observe(values.back()[0] > 0.0 ? 3.0 : -1.0);
      }
      sampler->update(0.5);
    }
    values.push_back(*sampler->theta(context.type));
    return values;
  };
  const auto a = run(42);
  const auto b = run(42);
  const auto c = run(43);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  EXPECT_NE(a.front(), c.front());
  EXPECT_NE(a.back(), c.back());
  // Training moved θ away from zero, so later samples came from chains.
  EXPECT_GT(a.back().norm(), 0.0);
}

}  // namespace
}  // namespace refinery::learned
