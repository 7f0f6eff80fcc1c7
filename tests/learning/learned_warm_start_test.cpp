// The warm start's maximum-likelihood fit (reference_fit.h): it recovers the θ of values
// drawn from a known exp-linear density, and after a fit to a discrete reference (the
// hand-coded sampler's kind: a few spots) the sampler's own Metropolis draws have the
// reference's feature means within a stated tolerance and lie near its spots.
#include <gtest/gtest.h>

#include "learning_support.h"
#include "reference_fit.h"

namespace refinery::learned {
namespace {

using testing::lineContext;
using testing::makeLearned;
using testing::vec;

/// The 2-D square of a base pose, 1.2 m a side around the target.
SampleContext squareContext() {
  SampleContext context;
  context.parameter = "bp_can1";
  context.type = "base_pose";
  context.target = "can1";
  context.bounds.lower = Eigen::Vector2d::Constant(-0.6);
  context.bounds.upper = Eigen::Vector2d::Constant(0.6);
  return context;
}

/// The hand-coded base spots at 0.5 m (hand_coded_sampler.cpp's layout).
std::vector<Eigen::VectorXd> baseSpots() {
  const double d = 0.5;
  std::vector<Eigen::VectorXd> spots;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{-d, 0.0},
                                                                   {-d, 0.5 * d},
                                                                   {-d, -0.5 * d},
                                                                   {-d, d},
                                                                   {-d, -d},
                                                                   {0.0, d},
                                                                   {0.0, -d},
                                                                   {d, 0.0},
                                                                   {d, d},
                                                                   {d, -d}})
    spots.push_back(Eigen::Vector2d(x, y));
  return spots;
}

double nearestSpot(const Eigen::VectorXd& x, const std::vector<Eigen::VectorXd>& spots) {
  double best = 1e9;
  for (const auto& s : spots) best = std::min(best, (x - s).norm());
  return best;
}

TEST(WarmStart, RecoversTheThetaOfValuesDrawnFromAKnownDensity) {
  // q ∝ exp(3x) on [0, 1] (f = target_distance = x): 4000 draws by the sampler itself.
  auto truth = makeLearned("{features: [target_distance]}");
  const SampleContext context = lineContext();
  truth->setTheta("t", vec({3.0}));
  Rng rng(7);
  std::vector<Eigen::VectorXd> values;
  for (int i = 0; i < 4000; ++i) values.push_back(truth->sample(context, rng).values);

  auto fitted = makeLearned("{features: [target_distance]}");
  fitted->addReference(context, values, rng);
  const auto lines = fitted->fitReference(1e-6);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("t: 1 contexts"), std::string::npos) << lines[0];
  ASSERT_NE(fitted->theta("t"), nullptr);
  // The ML estimate's standard error here is about 0.06; the normaliser's 512 points add a
  // little more.
  EXPECT_NEAR((*fitted->theta("t"))[0], 3.0, 0.3);
}

TEST(WarmStart, TheFittedSamplerReproducesADiscreteReferenceWithinTolerance) {
  const std::string settings = "{features: [target_distance, {rbf: {k: 5, width: 0.5}}]}";
  auto sampler = makeLearned(settings);
  const SampleContext context = squareContext();
  const auto spots = baseSpots();
  Rng rng(11);
  sampler->addReference(context, spots, rng);
  sampler->fitReference(0.01);

  // Draws by the sampler's own Metropolis chains against the reference's feature means.
  const int n = 3000;
  auto plain = makeLearned(settings);  // θ = 0: uniform
  const FeatureContext features = makeFeatureContext(context);
  const FeatureSet& f = sampler->settings().features;
  Eigen::VectorXd reference_mean = Eigen::VectorXd::Zero(f.size(2));
  for (const auto& s : spots) reference_mean += f.evaluate(features, s);
  reference_mean /= static_cast<double>(spots.size());

  Eigen::VectorXd fitted_mean = Eigen::VectorXd::Zero(f.size(2));
  Eigen::VectorXd uniform_mean = Eigen::VectorXd::Zero(f.size(2));
  double fitted_gap = 0.0, uniform_gap = 0.0;
  Rng draw(3), uniform_rng(4);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd x = sampler->sample(context, draw).values;
    ASSERT_TRUE(context.bounds.contains(x));
    fitted_mean += f.evaluate(features, x);
    fitted_gap += nearestSpot(x, spots);
    const Eigen::VectorXd u = plain->sample(context, uniform_rng).values;
    uniform_mean += f.evaluate(features, u);
    uniform_gap += nearestSpot(u, spots);
  }
  fitted_mean /= n;
  uniform_mean /= n;
  // The stated tolerance: every feature mean within 0.05 of the reference's (features lie
  // in [0, 1]); uniform values miss it by far more, so the test can fail.
  EXPECT_LT((fitted_mean - reference_mean).cwiseAbs().maxCoeff(), 0.05)
      << "fitted " << fitted_mean.transpose() << "\nreference " << reference_mean.transpose();
  EXPECT_GT((uniform_mean - reference_mean).cwiseAbs().maxCoeff(), 0.1);
  // And the values gather at the spots (as far as 0.5 m wide bumps can): on average at most
  // 0.6 times as far from the nearest one as uniform values (measured: 0.51).
  EXPECT_LT(fitted_gap, 0.6 * uniform_gap) << fitted_gap / n << " vs " << uniform_gap / n;
}

TEST(WarmStart, TheFitIsConcaveNewtonFromZeroAndZeroWithoutInformation) {
  // Reference values spread exactly as the uniform points: nothing to learn, θ stays ~0.
  auto sampler = makeLearned("{features: [target_distance]}");
  const SampleContext context = lineContext();
  std::vector<Eigen::VectorXd> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(vec({i / 100.0}));
  Rng rng(5);
  sampler->addReference(context, grid, rng);
  sampler->fitReference(0.01);
  EXPECT_NEAR((*sampler->theta("t"))[0], 0.0, 0.5);
  // A fit forgets its references: a second one has nothing.
  EXPECT_TRUE(sampler->fitReference(0.01).empty());
}

TEST(WarmStart, RefusesEmptyOrMismatchedExamples) {
  EXPECT_THROW(fitReference({}, 0.01), std::invalid_argument);
  ReferenceExample a{vec({0.5}), Eigen::MatrixXd::Ones(4, 1)};
  ReferenceExample b{vec({0.5, 0.5}), Eigen::MatrixXd::Ones(4, 2)};
  EXPECT_THROW(fitReference({a, b}, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace refinery::learned
