// The collision plugins' YAML settings: strict keys with located messages, and what
// padding and penetration_tolerance do (identically in both plugins).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plugin_worlds.h"
#include "refinery/error.h"
#include "refinery/robot_state.h"
#include "refinery/sdk/conformance/collision_test_helpers.h"
#include "test_robots.h"

namespace refinery {
namespace {

using testing::at;
using testing::single;

class CollisionSettings : public ::testing::TestWithParam<std::string> {};

std::string errorOf(const std::string& plugin, const std::string& yaml,
                    std::shared_ptr<const RobotModel> robot = nullptr) {
  PluginLoader loader;
  PluginContext context;
  context.robot = std::move(robot);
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
  EXPECT_NE(
      m.find("hull_max_vertices, mesh_as, padding, penetration_tolerance, plugin, self_padding"),
      std::string::npos)
      << m;
  m = errorOf(GetParam(), "padding: -0.01\n");
  EXPECT_NE(m.find("run.yaml:2:10"), std::string::npos) << m;
  EXPECT_NE(m.find(">= 0"), std::string::npos) << m;
  m = errorOf(GetParam(), "penetration_tolerance: abc\n");
  EXPECT_NE(m.find("expected a number"), std::string::npos) << m;
  m = errorOf(GetParam(), "hull_max_vertices: 4\n");
  EXPECT_NE(m.find("at least 8"), std::string::npos) << m;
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

TEST_P(CollisionSettings, PaddingGrowsRobotLinksNotFreeObjects) {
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

using PairList = std::vector<std::pair<std::string, std::string>>;

// A can held by the hand, 2 cm (padding / 2) from a post, a table under it and a second
// can on the table: with padding 0.04 the held can collides with all three; once detached
// it is no longer padded and rests on the table between its neighbours.
TEST_P(CollisionSettings, PaddingGrowsObjectsOnlyWhileAttached) {
  auto robot = testing::loadConformanceArm(false);
  RobotState state(robot);  // zero: the hand (a 0.05 sphere) at (1.1, 0, 0.25)
  const double padding = 0.04;
  const PairList held = {{"can", "can2"}, {"can", "post"}, {"can", "table"}};
  for (const double p : {0.0, padding}) {
    auto w = test::makePluginWorld(GetParam(), robot, "{padding: " + std::to_string(p) + "}");
    w->setRobotState(state);
    // The can (radius 0.03, 0.1 tall) at (1.3, 0, 0.25); its table top at z = 0.2.
    w->addObject("can", single(Shape::cylinder(0.03, 0.1)), at(1.3, 0, 0.25));
    w->addObject("table", single(Shape::box(0.08, 0.3, 0.1)), at(1.3, 0, 0.15));
    w->addObject("post", single(Shape::box(0.1, 0.1, 1.0)), at(1.33 + padding / 2 + 0.05, 0, 0.5));
    w->addObject("can2", single(Shape::cylinder(0.03, 0.1)),
                 at(1.3, -(0.03 + padding / 2 + 0.03), 0.25));
    ASSERT_FALSE(w->inCollision()) << "padding " << p << ": free objects are not padded";

    w->attachObject("can", "hand", at(0.2, 0, 0));
    CollisionReport report;
    w->inCollision(&report);
    EXPECT_EQ(testing::pairsOf(report), p > 0.0 ? held : PairList{}) << "padding " << p;
    EXPECT_NEAR(w->distance("can", "post"), p > 0.0 ? -padding / 2 : padding / 2, 0.003);
    // A clone of the world holding the can pads it too.
    EXPECT_EQ(w->clone()->inCollision(), p > 0.0) << "padding " << p;

    w->detachObject("can");
    w->inCollision(&report);
    EXPECT_EQ(testing::pairsOf(report), PairList{}) << "padding " << p << ", detached";
    EXPECT_NEAR(w->distance("can", "post"), padding / 2, 0.003);
    auto detached = w->clone();
    EXPECT_FALSE(detached->inCollision()) << "padding " << p << ", detached clone";

    // Held again (in the world and in the detached clone), and moved by the arm.
    for (CollisionWorld* world : {w.get(), detached.get()}) {
      world->attachObject("can", "hand", at(0.2, 0, 0));
      EXPECT_EQ(world->inCollision(), p > 0.0) << "padding " << p << ", attached again";
      world->detachObject("can");
      EXPECT_FALSE(world->inCollision()) << "padding " << p << ", detached again";
    }
  }
}

// pr2_lite's tucked arms sit millimetres apart. Padding guards against the world only:
// self_padding (default 0) is the clearance two robot parts keep, so the tucked pose is
// free with 4 mm of padding (they are about 1 mm apart), and collides when 2 mm are asked for.
TEST_P(CollisionSettings, SelfPaddingIsSeparateFromPadding) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  auto robot = RobotModel::load(urdf);
  RobotState state(robot);
  for (const auto& [variable, value] : robot->groupState("arms", "tucked"))
    state.setPosition(variable, value);
  for (const double self : {0.0, 0.002, 0.008}) {
    auto w = test::makePluginWorld(GetParam(), robot,
                                   "{padding: 0.004, self_padding: " + std::to_string(self) + "}");
    w->setRobotState(state);
    CollisionReport report;
    EXPECT_EQ(w->inCollision(&report), self > 0.0) << "self_padding " << self;
    for (const auto& c : report.contacts)
      EXPECT_TRUE(robot->linkIndex(c.body_a) >= 0 && robot->linkIndex(c.body_b) >= 0)
          << c.body_a << " ~ " << c.body_b;
    // A post 3 mm from the base: padding still guards against the world.
    const Pose base = state.linkPose(robot->linkIndex("base_link"));
    w->addObject("post", single(Shape::box(0.1, 0.1, 0.2)), base * at(0.0, 0.0, -0.1 - 0.003));
    EXPECT_TRUE(w->inCollision(&report));
    EXPECT_TRUE(report.involves("post")) << "self_padding " << self;
  }
  const std::string m = errorOf(GetParam(), "padding: 0.004\nself_padding: 0.01\n");
  EXPECT_NE(m.find("self_padding must be at most 2 x padding"), std::string::npos) << m;
}

// self_padding_groups: the clearance only between parts of different named groups. Boxes
// held 1 mm apart, one in each hand, collide with a self_padding of 2 mm; a box fixed to the
// torso (in no named group) 1 mm from the left hand's does not, as it does when every pair
// keeps the clearance. Clones keep the scope.
TEST_P(CollisionSettings, SelfPaddingGroupsKeepTheClearanceBetweenTheNamedGroupsOnly) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  auto robot = RobotModel::load(urdf);
  const RobotState state(robot);
  const auto hold = [&](CollisionWorld& w, const std::string& name, const std::string& link,
                        double y) {
    const Pose where = at(3.0, y, 1.0);  // far from the robot: only the boxes meet
    w.addObject(name, single(Shape::box(0.1, 0.1, 0.1)), where);
    w.attachObject(name, link, state.linkPose(robot->linkIndex(link)).inverse() * where);
  };
  for (const bool scoped : {true, false}) {
    auto w =
        test::makePluginWorld(GetParam(), robot,
                              std::string("{padding: 0.004, self_padding: 0.002") +
                                  (scoped ? ", self_padding_groups: [left_arm, right_arm]}" : "}"));
    w->setRobotState(state);
    hold(*w, "left_box", "l_gripper_palm_link", 0.0);
    hold(*w, "right_box", "r_gripper_palm_link", 0.101);
    hold(*w, "torso_box", "torso_lift_link", -0.101);
    CollisionReport report;
    ASSERT_TRUE(w->inCollision(&report)) << "scoped " << scoped;
    EXPECT_TRUE(report.involves("right_box")) << "scoped " << scoped;
    EXPECT_EQ(report.involves("torso_box"), !scoped) << "scoped " << scoped;
    w->removeObject("right_box");
    EXPECT_EQ(w->inCollision(), !scoped) << "scoped " << scoped << ", right box gone";
    EXPECT_EQ(w->clone()->inCollision(), !scoped) << "scoped " << scoped << ", a clone";
  }
  std::string m = errorOf(GetParam(),
                          "padding: 0.004\nself_padding: 0.002\n"
                          "self_padding_groups: [left_arm, tentacle]\n",
                          robot);
  EXPECT_NE(m.find("self_padding_groups"), std::string::npos) << m;
  EXPECT_NE(m.find("no group 'tentacle'"), std::string::npos) << m;
  EXPECT_NE(m.find("right_arm"), std::string::npos) << m;  // the groups it has
  m = errorOf(GetParam(), "padding: 0.004\nself_padding_groups: [left_arm]\n", robot);
  EXPECT_NE(m.find("needs self_padding > 0"), std::string::npos) << m;
}

// What a hand holds keeps self_padding from its own arm's links too, not only from the
// other arm's: a box the left hand holds, 1 mm above the left forearm (bare shapes), is in
// collision with a self_padding of 2 mm between [left_arm, right_arm]; 5 mm above, it is not.
TEST_P(CollisionSettings, AHeldObjectKeepsTheClearanceFromItsOwnArm) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  auto robot = RobotModel::load(urdf);
  const RobotState state(robot);
  const Pose forearm = state.linkPose(robot->linkIndex("l_forearm_link"));
  const Eigen::Vector3d along = forearm * Eigen::Vector3d(0.15, 0.0, 0.0);  // mid forearm
  const Pose palm = state.linkPose(robot->linkIndex("l_gripper_palm_link"));
  const auto hold_at = [&](CollisionWorld& w, double height) {
    if (w.hasObject("box")) w.removeObject("box");
    const Pose where = at(along.x(), along.y(), along.z() + height);
    w.addObject("box", single(Shape::box(0.02, 0.02, 0.02)), where);
    w.attachObject("box", "l_gripper_palm_link", palm.inverse() * where);
  };
  // The heights at which the bare box is 1 mm and 5 mm from the forearm.
  auto bare = test::makePluginWorld(GetParam(), robot, "{padding: 0.0}");
  bare->setRobotState(state);
  const auto height_at = [&](double gap) {
    double low = 0.0, high = 0.3;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (low + high);
      hold_at(*bare, mid);
      (bare->distance("box", "l_forearm_link") > gap ? high : low) = mid;
    }
    return high;
  };
  const double near = height_at(0.001), clear = height_at(0.005);
  hold_at(*bare, near);
  ASSERT_NEAR(bare->distance("box", "l_forearm_link"), 0.001, 2e-4);
  auto w = test::makePluginWorld(
      GetParam(), robot,
      "{padding: 0.004, self_padding: 0.002, self_padding_groups: [left_arm, right_arm]}");
  w->setRobotState(state);
  hold_at(*w, near);
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report)) << "1 mm from its own forearm";
  EXPECT_TRUE(report.involves("box"));
  EXPECT_TRUE(report.involves("l_forearm_link"));
  hold_at(*w, clear);
  EXPECT_FALSE(w->inCollision(&report)) << "5 mm from its own forearm";
}

TEST(CollisionSettingsSpheres, SelfPaddingGroupsAreRefused) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  const std::string m =
      errorOf("spheres", "padding: 0.004\nself_padding: 0.002\nself_padding_groups: [left_arm]\n",
              RobotModel::load(urdf));
  EXPECT_NE(m.find("run.yaml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("self_padding_groups"), std::string::npos) << m;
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

TEST_P(CollisionSettings, SimplifiedHullsStillCollide) {
  // An octahedron-like mesh sphere of radius 0.1 made of many vertices.
  auto mesh = std::make_shared<TriangleMesh>();
  const int n = 16;
  mesh->vertices.emplace_back(0, 0, 0.1);
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < n; ++j)
      mesh->vertices.emplace_back(0.1 * std::sin(M_PI * i / n) * std::cos(2 * M_PI * j / n),
                                  0.1 * std::sin(M_PI * i / n) * std::sin(2 * M_PI * j / n),
                                  0.1 * std::cos(M_PI * i / n));
  mesh->vertices.emplace_back(0, 0, -0.1);
  mesh->triangles.emplace_back(0, 1, 2);
  for (const char* yaml : {"{}", "{hull_max_vertices: 24}"}) {
    auto w = test::makePluginWorld(GetParam(), nullptr, yaml);
    w->addObject("ball", single(Shape::fromMesh(mesh)), at(0, 0, 0));
    w->addObject("probe", single(Shape::box(0.1, 0.1, 0.1)), at(0.05 + 0.08, 0, 0));  // 2 cm deep
    EXPECT_TRUE(w->inCollision()) << yaml;
    w->setObjectPose("probe", at(0.05 + 0.105, 0, 0));  // 5 mm away
    EXPECT_FALSE(w->inCollision()) << yaml;
    EXPECT_NEAR(w->distance("ball", "probe"), 0.005, 0.01) << yaml;
  }
}

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionSettings, ::testing::Values("bullet", "fcl"));

}  // namespace
}  // namespace refinery
