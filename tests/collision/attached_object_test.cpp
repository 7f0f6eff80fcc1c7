// A can held by the robot moves with the gripper and collides with the table it is pushed
// into; the pair with the link holding it is ignored. Both plugins, on the paper's scene.
#include <gtest/gtest.h>

#include "plugin_worlds.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_robots.h"

namespace refinery {
namespace {

class AttachedObject : public ::testing::TestWithParam<std::string> {};

std::vector<std::pair<std::string, std::string>> pairsWith(const CollisionReport& report,
                                                           const std::string& body) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& c : report.contacts)
    if (c.body_a == body || c.body_b == body) out.emplace_back(c.body_a, c.body_b);
  return out;
}

TEST_P(AttachedObject, HeldCanCollidesWithTheTableAndFollowsTheGripper) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf))
    GTEST_SKIP() << "no " << urdf << " (pr2_lite comes from the robot branch)";
  auto robot = RobotModel::load(urdf);
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  RobotState state(robot);
  scene->applyRobotInit(state);
  auto world = test::makePluginWorld(GetParam(), robot);
  world->setRobotState(state);
  SceneState scene_state(scene);
  populateCollisionWorld(scene_state, *world);

  const std::string link = "r_gripper_palm_link";
  const int palm = robot->linkIndex(link);
  ASSERT_GE(palm, 0);
  // Grasp can1 where it stands (it rests on the table: touching is no collision).
  const Pose palm_T_can = state.linkPose(palm).inverse() * scene_state.pose("can1");
  world->attachObject("can1", link, palm_T_can);
  scene_state.attach("can1", link, palm_T_can);
  // Attached after the robot moved (torso up, base placed): it stays where it stood.
  EXPECT_TRUE(world->objectPose("can1").isApprox(scene_state.pose("can1"), 1e-9));
  CollisionReport report;
  world->inCollision(&report);
  EXPECT_TRUE(pairsWith(report, "can1").empty()) << report.contacts.size() << " contacts";

  // Lowering the torso by 0.25 m pushes the held can 0.25 m down, into the table top.
  const double torso = state.position(robot->variableIndex("torso_lift_joint"));
  state.setPosition("torso_lift_joint", torso - 0.25);
  world->setRobotState(state);
  const Pose held = world->objectPose("can1");
  EXPECT_NEAR(held.translation().z(), scene->body("can1").pose.translation().z() - 0.25, 1e-9);
  EXPECT_TRUE(held.isApprox(scene_state.worldPose("can1", &state), 1e-9));
  ASSERT_TRUE(world->inCollision(&report));
  EXPECT_EQ(pairsWith(report, "can1"),
            (std::vector<std::pair<std::string, std::string>>{{"can1", "table"}}));
  EXPECT_FALSE(report.involves(link)) << "the can and the link holding it are never a pair";

  // Put down where it is: detached, it stays in the table while the robot moves away.
  world->detachObject("can1");
  state.setPosition("torso_lift_joint", torso);
  world->setRobotState(state);
  EXPECT_TRUE(world->objectPose("can1").isApprox(held, 1e-12));
  ASSERT_TRUE(world->inCollision(&report));
  EXPECT_EQ(pairsWith(report, "can1"),
            (std::vector<std::pair<std::string, std::string>>{{"can1", "table"}}));
}

TEST_P(AttachedObject, PaperSceneStartsCollisionFree) {
  // The robot 1 m from the table, its arms at zero or tucked, the cans resting on the top:
  // nothing touches deeper than the tolerance.
  auto robot = RobotModel::load(test::pr2LiteUrdf());
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  for (const bool tucked : {false, true}) {
    RobotState state(robot);
    scene->applyRobotInit(state);
    if (tucked)
      for (const auto& [variable, value] : robot->groupState("arms", "tucked"))
        state.setPosition(variable, value);
    auto world = test::makePluginWorld(GetParam(), robot);
    world->setRobotState(state);
    populateCollisionWorld(SceneState(scene), *world);
    CollisionReport report;
    EXPECT_FALSE(world->inCollision(&report))
        << (tucked ? "tucked: " : "zero: ") << report.contacts.front().body_a << "/"
        << report.contacts.front().body_b;
    // Lifting the cans 1 cm or sinking them 1 cm decides: only sinking collides.
    world->setObjectPose("can1", scene->body("can1").pose * Pose(Eigen::Translation3d(0, 0, 0.01)));
    EXPECT_FALSE(world->inCollision());
    world->setObjectPose("can1",
                         scene->body("can1").pose * Pose(Eigen::Translation3d(0, 0, -0.01)));
    ASSERT_TRUE(world->inCollision(&report));
    EXPECT_EQ(pairsWith(report, "can1"),
              (std::vector<std::pair<std::string, std::string>>{{"can1", "table"}}));
  }
}

INSTANTIATE_TEST_SUITE_P(Plugins, AttachedObject, ::testing::Values("bullet", "fcl"));

}  // namespace
}  // namespace refinery
