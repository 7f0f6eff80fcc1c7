// The plugins keep the verdicts of pairs whose bodies did not move (FreePairCache) and
// re-box only moved bodies. A long-lived world, whose caches are warm, must give the same
// verdicts and reports as a fresh clone (cold caches) after every change: arm states
// (most links stay put), a can moved into the gripper's way, an attach and a detach, a pair
// allowed, and queries with and without a report (an early exit leaves pairs untested).
#include <gtest/gtest.h>

#include "plugin_worlds.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_robots.h"

namespace refinery {
namespace {

class PairCache : public ::testing::TestWithParam<std::string> {};

std::vector<std::pair<std::string, std::string>> pairs(const CollisionReport& report) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& c : report.contacts) out.emplace_back(c.body_a, c.body_b);
  return out;
}

TEST_P(PairCache, WarmWorldAgreesWithAColdCloneAfterEveryChange) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  auto robot = RobotModel::load(urdf);
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  RobotState state(robot);
  scene->applyRobotInit(state);
  auto world = test::makePluginWorld(GetParam(), robot, "{padding: 0.01}");
  const SceneState scene_state(scene);
  populateCollisionWorld(scene_state, *world);
  world->setRobotState(state);

  const JointGroup& arm = robot->group("right_arm");
  Rng rng(7);
  int colliding = 0, checks = 0;
  const auto compare = [&](const std::string& step) {
    auto cold = world->clone();
    CollisionReport warm_report, cold_report;
    // Without a report first: a hit may end the query early, leaving pairs untested.
    const bool warm = world->inCollision();
    EXPECT_EQ(warm, cold->clone()->inCollision()) << step;
    EXPECT_EQ(world->inCollision(&warm_report), cold->inCollision(&cold_report)) << step;
    EXPECT_EQ(pairs(warm_report), pairs(cold_report)) << step;
    EXPECT_EQ(warm, !warm_report.contacts.empty()) << step;
    colliding += warm ? 1 : 0;
    ++checks;
  };
  const auto randomArm = [&] {
    Eigen::VectorXd q(static_cast<Eigen::Index>(arm.variables.size()));
    for (std::size_t k = 0; k < arm.variables.size(); ++k) {
      const auto& l = robot->variableLimits()[static_cast<std::size_t>(arm.variables[k])];
      q[static_cast<Eigen::Index>(k)] = rng.uniform(l.lower, l.upper);
    }
    state.setGroupPositions(arm, q);
    world->setRobotState(state);
  };

  for (int i = 0; i < 60; ++i) {
    randomArm();
    compare("arm state " + std::to_string(i));
    world->setRobotState(state);  // the same state again: nothing moved
    compare("arm state " + std::to_string(i) + " again");
  }
  // A can moved to where the gripper is, then back: only the can moved.
  const std::string palm = "r_gripper_palm_link";
  const Pose can_home = world->objectPose("obstruction1");
  world->setObjectPose("obstruction1", state.linkPose(robot->linkIndex(palm)));
  compare("obstruction1 in the gripper");
  world->setObjectPose("obstruction1", can_home);
  compare("obstruction1 back");
  // Held: padded from now on, and not checked against the palm.
  world->attachObject("obstruction1", palm, Pose::Identity());
  compare("obstruction1 attached");
  for (int i = 0; i < 20; ++i) {
    randomArm();
    compare("holding obstruction1, arm state " + std::to_string(i));
  }
  world->detachObject("obstruction1");
  compare("obstruction1 detached");
  world->setCollisionAllowed("obstruction1", "table", true);
  compare("obstruction1-table allowed");
  // The sequence must meet both verdicts, or it tests little.
  EXPECT_GT(colliding, 5);
  EXPECT_LT(colliding, checks - 5);
}

INSTANTIATE_TEST_SUITE_P(Plugins, PairCache, ::testing::Values("bullet", "fcl"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace refinery
