// The `uniform` sampler, loaded as a plugin: inside the bounds, reproducible under the
// seed, covering the box, and strict about its settings.
#include <gtest/gtest.h>

#include "plugin_support.h"
#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plugin_loader.h"

namespace refinery {
namespace {

PluginPtr<ParameterSampler> makeUniform(const std::string& yaml = "{plugin: uniform}") {
  PluginLoader loader(test::buildTreePlugins());
  return loader.create<ParameterSampler>("uniform", YAML::Load(yaml), {});
}

SampleContext cubeContext() {
  SampleContext context;
  context.parameter = "gp_can1";
  context.type = "grasp_pose";
  context.bounds.lower = Eigen::Vector3d(-0.15, -0.15, 0.0);
  context.bounds.upper = Eigen::Vector3d(0.15, 0.15, 0.3);
  return context;
}

TEST(UniformSampler, ValuesLieInsideTheBoundsAndCoverThem) {
  auto sampler = makeUniform();
  const SampleContext context = cubeContext();
  Rng rng(11);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d high = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd x = sampler->sample(context, rng).values;
    ASSERT_TRUE(context.bounds.contains(x)) << x.transpose();
    low = low.cwiseMin(x);
    high = high.cwiseMax(x);
    sum += x;
  }
  // Each coordinate reaches within 1% of its bounds and averages to the box centre.
  const Eigen::Vector3d span = context.bounds.upper - context.bounds.lower;
  EXPECT_TRUE(((low - context.bounds.lower).array() < 0.01 * span.array()).all());
  EXPECT_TRUE(((context.bounds.upper - high).array() < 0.01 * span.array()).all());
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d centre = 0.5 * (context.bounds.lower + context.bounds.upper);
  // Standard error of the mean of U(0, s) is s / sqrt(12 n); allow 5 of them.
  EXPECT_TRUE(((mean - centre).cwiseAbs().array() < 5.0 * span.array() / std::sqrt(12.0 * n)).all())
      << mean.transpose();
}

TEST(UniformSampler, SameSeedSameValuesDifferentSeedDifferentValues) {
  auto sampler = makeUniform();
  const SampleContext context = cubeContext();
  Rng a(42);
  Rng b(42);
  Rng c(43);
  bool any_difference = false;
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd xa = sampler->sample(context, a).values;
    EXPECT_EQ(xa, sampler->sample(context, b).values);
    any_difference = any_difference || xa != sampler->sample(context, c).values;
  }
  EXPECT_TRUE(any_difference);
}

TEST(UniformSampler, DegenerateDimensionGivesItsSingleValue) {
  auto sampler = makeUniform();
  SampleContext context = cubeContext();
  context.bounds.lower[2] = context.bounds.upper[2] = 0.1;
  Rng rng(5);
  EXPECT_DOUBLE_EQ(sampler->sample(context, rng).values[2], 0.1);
}

TEST(UniformSampler, InvalidBoundsAreAPluginError) {
  auto sampler = makeUniform();
  SampleContext context = cubeContext();
  context.bounds.lower[0] = 1.0;  // above the upper bound
  Rng rng(5);
  EXPECT_THROW(sampler->sample(context, rng), PluginError);
}

TEST(UniformSampler, UnknownSettingIsAConfigErrorNamingTheKey) {
  try {
    makeUniform("{plugin: uniform, sead: 3}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'sead'"), std::string::npos) << e.what();
  }
}

TEST(UniformSampler, CannotEnumerate) {
  auto sampler = makeUniform();
  EXPECT_FALSE(sampler->canEnumerate());
  EXPECT_THROW(sampler->enumerate(cubeContext()), PluginError);
}

}  // namespace
}  // namespace refinery
