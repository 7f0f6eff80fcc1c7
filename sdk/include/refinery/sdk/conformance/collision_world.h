#pragma once
/// @file
/// The conformance suite every CollisionWorld must pass (Refinery's "bullet" and "fcl"
/// plugins do; so should a third-party one). GoogleTest, value-parameterised over a factory
/// function, so it does not care how a world is made (plugin loader, direct construction).
///
/// Use it from ONE test source of your project (it defines the tests):
///
///     #include <refinery/sdk/conformance/collision_world.h>
///     using refinery::testing::CollisionWorldConformance;   // the fixture
///     INSTANTIATE_TEST_SUITE_P(MyPlugin, CollisionWorldConformance,
///         ::testing::Values(refinery::testing::CollisionWorldFactoryParam{
///             "my_plugin", [](std::shared_ptr<const refinery::RobotModel> robot) {
///               return std::shared_ptr<refinery::CollisionWorld>(makeMyWorld(robot)); }}),
///         refinery::testing::CollisionWorldFactoryParam::name);
///
/// and link GTest::gtest_main and refinery::core. The robot tests write a small planar-arm
/// URDF (and SRDF) to a temporary folder and load it with RobotModel::load.
///
/// What is checked (each a TEST_P below): an empty world is free; overlapping boxes,
/// spheres and cylinders collide and separated ones do not; distances match hand-computed
/// values; a report names every colliding pair once, in normalised order (body_a < body_b);
/// allowed pairs are skipped; setObjectPose moves, removeObject removes; attached objects
/// move with their link and ignore that link; detach keeps the world pose; clones are
/// independent; robot links follow setRobotState; self-collision honours the robot's
/// disabled pairs (adjacent links, SRDF) and setCollisionAllowed; firstCollidingState
/// answers as the states checked one at a time do.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "refinery/collision_world.h"
#include "refinery/error.h"
#include "refinery/geometry.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/sdk/conformance/collision_test_helpers.h"

namespace refinery::testing {

/// Makes a world; `robot` may be null (a world with objects only).
using CollisionWorldFactoryFn =
    std::function<std::shared_ptr<CollisionWorld>(std::shared_ptr<const RobotModel> robot)>;

struct CollisionWorldFactoryParam {
  std::string label;  ///< a C identifier: it names the instantiated tests
  CollisionWorldFactoryFn make;
  /// Tolerance of distance() against exact values, metres (rounded edges, GJK accuracy).
  double distance_tolerance = 2e-3;

  /// For INSTANTIATE_TEST_SUITE_P's name generator.
  static std::string name(const ::testing::TestParamInfo<CollisionWorldFactoryParam>& info) {
    return info.param.label;
  }
};

inline void PrintTo(const CollisionWorldFactoryParam& param, std::ostream* os) {
  *os << param.label;
}

/// The fixture: world(robot) makes a world through the parameter's factory.
class CollisionWorldConformance : public ::testing::TestWithParam<CollisionWorldFactoryParam> {
 protected:
  std::shared_ptr<CollisionWorld> world(std::shared_ptr<const RobotModel> robot = nullptr) const {
    auto w = GetParam().make(std::move(robot));
    if (!w) throw Error("the conformance factory '" + GetParam().label + "' returned null");
    return w;
  }
  double tol() const { return GetParam().distance_tolerance; }
};

}  // namespace refinery::testing

namespace refinery::testing {

using Pairs = std::vector<std::pair<std::string, std::string>>;

TEST_P(CollisionWorldConformance, EmptyWorldIsCollisionFree) {
  auto w = world();
  CollisionReport report;
  report.contacts.push_back(Contact{"stale", "entry", 0.0, Eigen::Vector3d::Zero()});
  EXPECT_FALSE(w->inCollision());
  EXPECT_FALSE(w->inCollision(&report));
  EXPECT_TRUE(report.contacts.empty()) << "inCollision(report) must clear the report";
}

TEST_P(CollisionWorldConformance, OverlappingBoxesCollideSeparatedDoNot) {
  auto w = world();
  w->addObject("box_a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("box_b", single(Shape::box(1, 1, 1)), at(0.95, 0, 0));
  CollisionReport report;
  EXPECT_TRUE(w->inCollision());
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"box_a", "box_b"}}));
  EXPECT_GT(report.contacts[0].depth, 0.0);
  EXPECT_TRUE(report.involves("box_b"));
  w->setObjectPose("box_b", at(1.05, 0, 0));
  EXPECT_FALSE(w->inCollision());
  // A rotated box: 45 degrees about z, its corner reaches 0.5 * sqrt(2) = 0.707 from its centre.
  Pose rotated = at(1.2, 0, 0);
  rotated.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w->setObjectPose("box_b", rotated);
  EXPECT_TRUE(w->inCollision());
  rotated.translation().x() = 1.25;
  w->setObjectPose("box_b", rotated);
  EXPECT_FALSE(w->inCollision());
}

TEST_P(CollisionWorldConformance, SpheresAndCylinders) {
  auto w = world();
  w->addObject("ball", single(Shape::sphere(0.5)), at(0, 0, 0));
  w->addObject("pebble", single(Shape::sphere(0.25)), at(0.7, 0, 0));
  EXPECT_TRUE(w->inCollision());
  w->setObjectPose("pebble", at(0.8, 0, 0));
  EXPECT_FALSE(w->inCollision());
  w->removeObject("pebble");

  // A cylinder's axis is its frame's z: radius 0.1 sideways, half length 0.5 up and down.
  w->addObject("can", single(Shape::cylinder(0.1, 1.0)), at(3, 0, 0));
  w->addObject("cube", single(Shape::box(0.1, 0.1, 0.1)), at(3.14, 0, 0));
  EXPECT_TRUE(w->inCollision());
  w->setObjectPose("cube", at(3.16, 0, 0));
  EXPECT_FALSE(w->inCollision());
  w->setObjectPose("cube", at(3, 0, 0.54));
  EXPECT_TRUE(w->inCollision());
  w->setObjectPose("cube", at(3, 0, 0.56));
  EXPECT_FALSE(w->inCollision());
  // The corner region of a cylinder is round: a cube diagonal to its rim misses it where a
  // box of the cylinder's bounding size would not.
  w->setObjectPose("cube", at(3 + 0.13, 0.13, 0));
  EXPECT_FALSE(w->inCollision());
  // Sphere against cylinder.
  w->setObjectPose("cube", at(3, 0, 2));
  w->setObjectPose("ball", at(3.55, 0, 0));
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"ball", "can"}}));
  w->setObjectPose("ball", at(3.65, 0, 0));
  EXPECT_FALSE(w->inCollision());
}

TEST_P(CollisionWorldConformance, DistancesMatchHandComputedValues) {
  auto w = world();
  w->addObject("a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("b", single(Shape::box(1, 1, 1)), at(2, 0, 0));
  EXPECT_NEAR(w->distance("a", "b"), 1.0, tol());
  EXPECT_NEAR(w->distance("b", "a"), 1.0, tol());
  w->addObject("s", single(Shape::sphere(0.2)), at(0, 1, 0));
  EXPECT_NEAR(w->distance("a", "s"), 0.3, tol());
  // Nearest to a box edge: from (1, 1, 0) to the edge at (0.5, 0.5, z).
  w->setObjectPose("s", at(1, 1, 0));
  EXPECT_NEAR(w->distance("a", "s"), std::sqrt(0.5) - 0.2, tol());
  w->addObject("t", single(Shape::sphere(0.25)), at(1, 2, 0));
  EXPECT_NEAR(w->distance("s", "t"), 1.0 - 0.45, tol());
  // A cylinder lying along x (rotated about y): its end is 0.5 from its centre.
  Pose lying = at(0, 0, 3);
  lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  w->addObject("c", single(Shape::cylinder(0.1, 1.0)), lying);
  w->setObjectPose("b", at(1.2, 0, 3));
  EXPECT_NEAR(w->distance("b", "c"), 1.2 - 0.5 - 0.5, tol());
  w->setObjectPose("b", at(0, 0, 3 + 0.1 + 0.5 + 0.25));
  EXPECT_NEAR(w->distance("b", "c"), 0.25, tol());
  // Penetration: boxes overlapping by 0.1 along x give a distance of about -0.1.
  w->setObjectPose("b", at(0.9, 0, 0));
  const double d = w->distance("a", "b");
  EXPECT_LE(d, 0.0);
  EXPECT_GE(d, -0.1 - 0.01);
  EXPECT_THROW(w->distance("a", "no_such_body"), Error);
}

TEST_P(CollisionWorldConformance, ReportNamesEveryPairOnceInNormalisedOrder) {
  auto w = world();
  // Added in reverse alphabetical order, so an implementation that keeps insertion order
  // in the pair would fail the normalisation.
  w->addObject("zeta", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("beta", single(Shape::box(1, 1, 1)), at(0.5, 0, 0));
  w->addObject("alpha", single(Shape::box(1, 1, 1)), at(0.25, 0.5, 0));
  w->addObject("far", single(Shape::box(1, 1, 1)), at(10, 0, 0));
  // A body of two shapes that both overlap "far2" is still one pair.
  std::vector<PlacedShape> twin = single(Shape::box(0.2, 0.2, 0.2), at(-0.2, 0, 0));
  twin.push_back(single(Shape::sphere(0.1), at(0.2, 0, 0))[0]);
  w->addObject("twin", twin, at(20, 0, 0));
  w->addObject("far2", single(Shape::box(1, 0.1, 0.1)), at(20, 0, 0));
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  Pairs pairs = pairsOf(report);
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(pairs,
            (Pairs{{"alpha", "beta"}, {"alpha", "zeta"}, {"beta", "zeta"}, {"far2", "twin"}}));
  for (const auto& c : report.contacts) EXPECT_LT(c.body_a, c.body_b);
}

TEST_P(CollisionWorldConformance, AllowedPairsAreSkipped) {
  auto w = world();
  // Allowed before the object exists: pairs are by name.
  w->setCollisionAllowed("b", "a", true);
  w->addObject("a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("b", single(Shape::box(1, 1, 1)), at(0.5, 0, 0));
  w->addObject("c", single(Shape::sphere(0.2)), at(5, 0, 0));
  EXPECT_FALSE(w->inCollision());
  w->setObjectPose("c", at(0.9, 0, 0));  // c now touches b (and a? no: a ends at 0.5)
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"b", "c"}}));
  // Many queries with nothing moving first: a backend that caches pairs (Bullet's
  // broadphase settles still bodies) must still see a change of the allowed pairs.
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(w->inCollision());
  w->setCollisionAllowed("a", "b", false);
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"a", "b"}, {"b", "c"}}));
  w->setCollisionAllowed("c", "b", true);
  w->setCollisionAllowed("a", "b", true);
  EXPECT_FALSE(w->inCollision());
}

TEST_P(CollisionWorldConformance, SetObjectPoseMovesAndObjectPoseReadsBack) {
  auto w = world();
  w->addObject("a", single(Shape::box(0.2, 0.2, 0.2)), at(0, 0, 0));
  w->addObject("b", single(Shape::box(0.2, 0.2, 0.2)), at(1, 1, 1));
  EXPECT_FALSE(w->inCollision());
  Pose p = at(0.1, 0.1, 0.1);
  p.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  w->setObjectPose("b", p);
  EXPECT_TRUE(w->inCollision());
  EXPECT_TRUE(w->objectPose("b").isApprox(p, 1e-12));
  EXPECT_THROW(w->setObjectPose("nobody", p), Error);
  EXPECT_THROW(w->objectPose("nobody"), Error);
}

TEST_P(CollisionWorldConformance, RemoveAndAddAgain) {
  auto w = world();
  w->addObject("a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("b", single(Shape::box(1, 1, 1)), at(0.5, 0, 0));
  w->addObject("c", single(Shape::box(1, 1, 1)), at(5, 0, 0));
  EXPECT_TRUE(w->hasObject("a"));
  EXPECT_THROW(w->addObject("a", single(Shape::sphere(1)), at(0, 0, 0)), Error);
  w->removeObject("a");
  EXPECT_FALSE(w->hasObject("a"));
  EXPECT_FALSE(w->inCollision());
  EXPECT_THROW(w->removeObject("a"), Error);
  // The remaining bodies still work after a removal in the middle.
  w->setObjectPose("c", at(1.0, 0, 0));
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"b", "c"}}));
  w->addObject("a", single(Shape::sphere(0.1)), at(-3, 0, 0));
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"b", "c"}}));
}

TEST_P(CollisionWorldConformance, InvalidShapesAreRefused) {
  auto w = world();
  EXPECT_THROW(w->addObject("neg", single(Shape::box(1, -1, 1)), at(0, 0, 0)), Error);
  EXPECT_THROW(w->addObject("nan", single(Shape::sphere(std::nan(""))), at(0, 0, 0)), Error);
  EXPECT_THROW(w->addObject("zero", single(Shape::cylinder(0.1, 0.0)), at(0, 0, 0)), Error);
  EXPECT_FALSE(w->hasObject("neg"));
  EXPECT_FALSE(w->hasObject("nan"));
  // A refused object leaves no trace: the name is still free.
  w->addObject("neg", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  EXPECT_TRUE(w->hasObject("neg"));
}

TEST_P(CollisionWorldConformance, CloneIsIndependent) {
  auto w = world();
  w->addObject("a", single(Shape::box(1, 1, 1)), at(0, 0, 0));
  w->addObject("b", single(Shape::box(1, 1, 1)), at(3, 0, 0));
  w->setCollisionAllowed("a", "c", true);
  auto copy = w->clone();
  ASSERT_TRUE(copy);
  EXPECT_TRUE(copy->hasObject("a"));
  copy->setObjectPose("b", at(0.5, 0, 0));
  EXPECT_TRUE(copy->inCollision());
  EXPECT_FALSE(w->inCollision());
  EXPECT_TRUE(w->objectPose("b").isApprox(at(3, 0, 0)));
  copy->addObject("c", single(Shape::box(1, 1, 1)), at(0, 0, 0.5));  // allowed with a (copied)
  copy->removeObject("b");
  EXPECT_FALSE(copy->inCollision());
  EXPECT_FALSE(w->hasObject("c"));
  EXPECT_TRUE(w->hasObject("b"));
  w->setObjectPose("b", at(0.5, 0, 0));
  EXPECT_TRUE(w->inCollision());
}

// --- with a robot ---------------------------------------------------------------------

TEST_P(CollisionWorldConformance, RobotLinksFollowTheRobotState) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  w->setRobotState(state);  // arm stretched along +x at height 0.25
  w->addObject("post", single(Shape::box(0.1, 0.1, 1.0)), at(0, 0.8, 0.5));
  EXPECT_FALSE(w->inCollision());
  state.setPosition("shoulder", M_PI / 2);  // the arm now points along +y, through the post
  w->setRobotState(state);
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"forearm", "post"}}));
  EXPECT_FALSE(report.involves("base_link"));
  EXPECT_NEAR(w->distance("hand", "post"), 1.1 - 0.05 - 0.85, tol());
  state.setPosition("shoulder", -M_PI / 2);
  w->setRobotState(state);
  EXPECT_FALSE(w->inCollision());
  EXPECT_NEAR(w->distance("hand", "post"), 1.1 + 0.75 - 0.05, tol());
  EXPECT_THROW(w->addObject("forearm", single(Shape::sphere(0.1)), at(5, 5, 5)), Error);
}

TEST_P(CollisionWorldConformance, SelfCollisionHonoursTheRobotsDisabledPairs) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  w->setRobotState(state);
  // Adjacent links overlap at their joints (base_link/upper_arm at the shoulder) and are
  // never reported.
  EXPECT_FALSE(w->inCollision());
  state.setPosition("elbow", 2.8);  // forearm and hand fold back into the base
  w->setRobotState(state);
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"base_link", "forearm"}, {"base_link", "hand"}}));

  auto with_srdf = loadConformanceArm(true);  // disables base_link / forearm
  auto w2 = world(with_srdf);
  RobotState state2(with_srdf);
  state2.setPosition("elbow", 2.8);
  w2->setRobotState(state2);
  ASSERT_TRUE(w2->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"base_link", "hand"}}));
  w2->setCollisionAllowed("hand", "base_link", true);
  EXPECT_FALSE(w2->inCollision());
  // Disallowing a pair the robot disables turns its check back on.
  w2->setCollisionAllowed("forearm", "base_link", false);
  ASSERT_TRUE(w2->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"base_link", "forearm"}}));
}

TEST_P(CollisionWorldConformance, AttachedObjectMovesWithItsLinkAndIgnoresIt) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  w->setRobotState(state);
  const int hand = robot->linkIndex("hand");
  ASSERT_GE(hand, 0);
  // A cube held so that it overlaps the hand sphere but not the forearm.
  const Pose hand_T_cube = at(0.08, 0, 0);
  w->addObject("cube", single(Shape::box(0.1, 0.1, 0.1)), state.linkPose(hand) * hand_T_cube);
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"cube", "hand"}}));
  w->attachObject("cube", "hand", hand_T_cube);
  EXPECT_FALSE(w->inCollision());

  w->addObject("post", single(Shape::box(0.1, 0.1, 1.0)), at(-1.22, 0, 0.5));
  state.setPosition("shoulder", M_PI / 2);
  w->setRobotState(state);
  EXPECT_TRUE(w->objectPose("cube").isApprox(state.linkPose(hand) * hand_T_cube, 1e-9));
  EXPECT_FALSE(w->inCollision());
  // Swing the arm so that only the held cube (1.18 from the shoulder, beyond the hand)
  // reaches the post.
  state.setPosition("shoulder", 3.1);
  w->setRobotState(state);
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"cube", "post"}}));
  EXPECT_THROW(w->attachObject("cube", "no_such_link", hand_T_cube), Error);
  EXPECT_THROW(w->attachObject("nothing", "hand", hand_T_cube), Error);
}

TEST_P(CollisionWorldConformance, DetachKeepsTheWorldPose) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  const int hand = robot->linkIndex("hand");
  const Pose hand_T_cube = at(0.08, 0, 0);
  w->setRobotState(state);
  w->addObject("cube", single(Shape::box(0.1, 0.1, 0.1)), at(0, 0, 5));
  w->attachObject("cube", "hand", hand_T_cube);
  state.setPosition("shoulder", 1.0);
  w->setRobotState(state);
  const Pose held = state.linkPose(hand) * hand_T_cube;
  EXPECT_TRUE(w->objectPose("cube").isApprox(held, 1e-9));
  w->detachObject("cube");
  EXPECT_TRUE(w->objectPose("cube").isApprox(held, 1e-9));
  // Detached, it overlaps the hand again (no longer ignored) and stays when the arm moves.
  CollisionReport report;
  ASSERT_TRUE(w->inCollision(&report));
  EXPECT_EQ(pairsOf(report), (Pairs{{"cube", "hand"}}));
  state.setPosition("shoulder", -1.0);
  w->setRobotState(state);
  EXPECT_TRUE(w->objectPose("cube").isApprox(held, 1e-9));
  EXPECT_FALSE(w->inCollision());
  EXPECT_THROW(w->detachObject("cube"), Error);
}

/// The conformance arm (at its zero state) holds a cube in its hand, 8 cm beyond it, and a
/// post stands where the arm swung to +y (shoulder at pi/2) passes through it.
inline void holdCubeBesidePost(CollisionWorld& w) {
  w.addObject("cube", single(Shape::box(0.1, 0.1, 0.1)), at(0, 0, 5));
  w.attachObject("cube", "hand", at(0.08, 0, 0));
  w.addObject("post", single(Shape::box(0.1, 0.1, 1.0)), at(0, 0.8, 0.5));
}

TEST_P(CollisionWorldConformance, CloneWithRobotIsIndependent) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  w->setRobotState(state);
  holdCubeBesidePost(*w);
  auto copy = w->clone();
  state.setPosition("shoulder", M_PI / 2);
  copy->setRobotState(state);
  EXPECT_TRUE(copy->inCollision());
  EXPECT_FALSE(w->inCollision());
  copy->detachObject("cube");
  state.setPosition("shoulder", 0.0);
  w->setRobotState(state);
  EXPECT_TRUE(w->objectPose("cube").isApprox(
      state.linkPose(robot->linkIndex("hand")) * at(0.08, 0, 0), 1e-9));
}

TEST_P(CollisionWorldConformance, ABatchOfStatesAnswersAsEachStateAlone) {
  auto robot = loadConformanceArm(false);
  auto w = world(robot);
  RobotState state(robot);
  w->setRobotState(state);
  // A held cube, a post the arm sweeps through and a wall it cannot reach, then states
  // of both joints on a grid: some free, some hitting the post (with the forearm, the
  // hand or the cube), some folded into the base.
  holdCubeBesidePost(*w);
  w->addObject("wall", single(Shape::box(0.1, 4.0, 1.0)), at(-3.0, 0, 0.5));
  const std::vector<int> variables = {robot->variableIndex("shoulder"),
                                      robot->variableIndex("elbow")};
  Eigen::MatrixXd grid(2, 17 * 9);
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 9; ++j) grid.col(9 * i + j) << -M_PI + i * M_PI / 8, -2.9 + j * 0.725;
  std::vector<bool> alone(static_cast<std::size_t>(grid.cols()));
  for (Eigen::Index c = 0; c < grid.cols(); ++c) {
    state.setPosition(variables[0], grid(0, c));
    state.setPosition(variables[1], grid(1, c));
    w->setRobotState(state);
    alone[static_cast<std::size_t>(c)] = w->inCollision();
  }
  ASSERT_NE(std::count(alone.begin(), alone.end(), true), 0);
  ASSERT_NE(std::count(alone.begin(), alone.end(), false), 0);
  // Every run of states from each start: the first colliding one, whatever the batch size.
  for (Eigen::Index from = 0; from < grid.cols(); ++from) {
    for (const Eigen::Index length : {Eigen::Index{1}, Eigen::Index{3}, Eigen::Index{11}}) {
      const Eigen::Index n = std::min(length, grid.cols() - from);
      long expected = -1;
      for (Eigen::Index k = 0; k < n && expected < 0; ++k)
        if (alone[static_cast<std::size_t>(from + k)]) expected = static_cast<long>(k);
      EXPECT_EQ(w->firstCollidingState(state, variables, grid.middleCols(from, n)), expected)
          << "columns " << from << " .. " << from + n - 1;
    }
  }
  EXPECT_EQ(w->firstCollidingState(state, variables, Eigen::MatrixXd(2, 0)), -1);
  EXPECT_THROW(w->firstCollidingState(state, variables, Eigen::MatrixXd::Zero(3, 1)), Error);
  // The robot is placed again before other queries, as the interface asks.
  state.setPosition(variables[0], 0.0);
  state.setPosition(variables[1], 0.0);
  w->setRobotState(state);
  EXPECT_FALSE(w->inCollision());
}

TEST_P(CollisionWorldConformance, RobotStateWithoutARobotIsAnError) {
  auto robot = loadConformanceArm(false);
  auto w = world();
  RobotState state(robot);
  EXPECT_THROW(w->setRobotState(state), Error);
  EXPECT_THROW(w->attachObject("x", "hand", Pose::Identity()), Error);
}

}  // namespace refinery::testing
