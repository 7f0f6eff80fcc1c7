// The collision plugins' YAML settings: strict keys with located messages, and what
// padding and penetration_tolerance do (identically in both plugins).
#include <gtest/gtest.h>

#include "plugin_worlds.h"
#include "refinery/error.h"
#include "refinery/robot_state.h"
#include "refinery/sdk/testing/collision_test_helpers.h"

namespace refinery {
namespace {

using testing::at;
using testing::single;

class CollisionSettings : public ::testing::TestWithParam<std::string> {};

std::string errorOf(const std::string& plugin, const std::string& yaml) {
  PluginLoader loader;
  PluginContext context;
  context.config_file = "run.yaml";
  context.key_path = "plugins.collision_world";
  YAML::Node config = YAML::Load("plugin: " + plugin + "\n" + yaml);
  try {
    loader.create<CollisionWorld>(plugin, config, context);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST_P(CollisionSettings, UnknownKeysAndBadValuesAreLocatedConfigErrors) {
  std::string m = errorOf(GetParam(), "paddding: 0.01\n");
  EXPECT_NE(m.find("run.yaml:2:1"), std::string::npos) << m;
  EXPECT_NE(m.find("plugins.collision_world"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'paddding'"), std::string::npos) << m;
  EXPECT_NE(m.find("mesh_as, padding, penetration_tolerance, plugin"), std::string::npos) << m;
  m = errorOf(GetParam(), "padding: -0.01\n");
  EXPECT_NE(m.find("run.yaml:2:10"), std::string::npos) << m;
  EXPECT_NE(m.find(">= 0"), std::string::npos) << m;
  m = errorOf(GetParam(), "penetration_tolerance: abc\n");
  EXPECT_NE(m.find("expected a number"), std::string::npos) << m;
  m = errorOf(GetParam(), "mesh_as: voxels\n");
  EXPECT_NE(m.find("unknown value 'voxels'"), std::string::npos) << m;
  EXPECT_NE(m.find("convex_hull"), std::string::npos) << m;
}

TEST(CollisionSettingsFcl, MeshSurfacesCannotBePadded) {
  const std::string m = errorOf("fcl", "mesh_as: mesh\npadding: 0.01\n");
  EXPECT_NE(m.find("padding needs mesh_as: convex_hull"), std::string::npos) << m;
  EXPECT_EQ(errorOf("fcl", "mesh_as: mesh\n"), "no error");
  // Bullet has convex hulls only.
  EXPECT_NE(errorOf("bullet", "mesh_as: mesh\n").find("unknown value 'mesh'"), std::string::npos);
}

TEST_P(CollisionSettings, PaddingGrowsRobotLinksOnly) {
  auto robot = testing::loadConformanceArm(false);
  RobotState state(robot);
  for (const double padding : {0.0, 0.03}) {
    auto w = test::makePluginWorld(GetParam(), robot, "{padding: " + std::to_string(padding) + "}");
    w->setRobotState(state);
    // 2 cm beside the forearm (which is 0.08 wide along y, centred on y = 0).
    w->addObject("post", single(Shape::box(0.1, 0.1, 1.0)), at(0.85, 0.04 + 0.02 + 0.05, 0.5));
    // Two objects 2 cm apart are not padded.
    w->addObject("a", single(Shape::box(0.1, 0.1, 0.1)), at(5, 0, 0));
    w->addObject("b", single(Shape::box(0.1, 0.1, 0.1)), at(5.12, 0, 0));
    CollisionReport report;
    EXPECT_EQ(w->inCollision(&report), padding > 0.02) << "padding " << padding;
    EXPECT_FALSE(report.involves("a"));
    if (padding > 0.0) {
      EXPECT_TRUE(report.involves("forearm"));
    }
  }
}

TEST_P(CollisionSettings, PenetrationToleranceIgnoresShallowContacts) {
  for (const double tolerance : {1e-5, 0.01}) {
    auto w = test::makePluginWorld(GetParam(), nullptr,
                                   "{penetration_tolerance: " + std::to_string(tolerance) + "}");
    w->addObject("a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
    w->addObject("b", single(Shape::box(1, 1, 1)), at(0.995, 0, 0));  // 5 mm deep
    EXPECT_EQ(w->inCollision(), tolerance < 0.005) << "tolerance " << tolerance;
    // Resting exactly on top: touching, never a collision.
    w->setObjectPose("b", at(0, 0, 1.0));
    w->addObject("can", single(Shape::cylinder(0.05, 0.25)), at(2, 0, 0.5 + 0.125));
    w->addObject("block", single(Shape::box(1, 1, 1)), at(2, 0, 0));
    EXPECT_FALSE(w->inCollision()) << "tolerance " << tolerance;
  }
}

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionSettings, ::testing::Values("bullet", "fcl"));

}  // namespace
}  // namespace refinery
