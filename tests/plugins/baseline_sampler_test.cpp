// The `baseline` sampler's base spots, loaded as a plugin: the paper's square by default,
// a ring at base_distance with `base_headings`, and a located error for a ring too small.
#include <gtest/gtest.h>

#include <cmath>

#include "plugin_support.h"
#include "refinery/error.h"
#include "refinery/parameter_sampler.h"
#include "refinery/plan_steps.h"
#include "refinery/plugin_loader.h"

namespace refinery {
namespace {

std::vector<ParameterValue> baseSpots(const std::string& yaml) {
  PluginLoader loader(test::buildTreePlugins());
  auto sampler = loader.create<ParameterSampler>("baseline", YAML::Load(yaml), {});
  SampleContext context;
  context.parameter = "bp_can1";
  context.type = "base_pose";
  context.role = std::string(roles::kBase);
  context.bounds.lower = Eigen::Vector2d(-0.9, -0.9);
  context.bounds.upper = Eigen::Vector2d(0.9, 0.9);
  return sampler->enumerate(context);
}

TEST(BaselineSampler, TheSquaresCornersLieFartherThanBaseDistance) {
  const auto spots = baseSpots("{plugin: baseline, base_distance: 0.6}");
  ASSERT_EQ(spots.size(), 10u);
  int corners = 0;
  for (const auto& spot : spots) {
    if (std::abs(spot.values.norm() - 0.6 * std::sqrt(2.0)) < 1e-9) ++corners;
  }
  EXPECT_EQ(corners, 4);
}

TEST(BaselineSampler, BaseHeadingsPutEverySpotAtBaseDistanceTheRobotsSideFirst) {
  const auto spots = baseSpots("{plugin: baseline, base_distance: 0.8, base_headings: 8}");
  ASSERT_EQ(spots.size(), 8u);
  EXPECT_TRUE(spots.front().values.isApprox(Eigen::Vector2d(-0.8, 0.0)));
  for (std::size_t k = 0; k < spots.size(); ++k) {
    EXPECT_NEAR(spots[k].values.norm(), 0.8, 1e-9) << k;
    const double angle = std::atan2(spots[k].values.y(), spots[k].values.x());
    EXPECT_NEAR(std::remainder(angle - M_PI - k * M_PI / 4, 2 * M_PI), 0.0, 1e-9) << k;
  }
}

TEST(BaselineSampler, BaseHeadingsOfOneOrTwoAreALocatedError) {
  try {
    baseSpots("{plugin: baseline, base_headings: 2}");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("base_headings"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace refinery
