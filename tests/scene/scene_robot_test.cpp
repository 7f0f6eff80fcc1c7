// A scene's robot section sets the initial state of pr2_lite (a base given as the group
// of x, y, theta), and names that the robot lacks are errors.
#include <gtest/gtest.h>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "robot/temp_files.h"
#include "test_support.h"

namespace refinery {
namespace {

std::shared_ptr<const RobotModel> pr2Lite() {
  return RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf");
}

TEST(SceneRobot, GroupStatesJointsTorsoAndBase) {
  test::TempDir dir;
  const auto file = dir.write("s.yaml", R"(
robot:
  base: [0.5, -0.25, 1.0]
  torso: 0.3
  group_states: {right_arm: tucked, left_arm: untucked}
  joints: {r_wrist_roll_joint: 0.5}
)");
  auto scene = Scene::load(file);
  auto robot = pr2Lite();
  RobotState state(robot);
  scene->applyRobotInit(state);
  auto value = [&](const char* name) { return state.position(robot->variableIndex(name)); };
  EXPECT_DOUBLE_EQ(value("x"), 0.5);
  EXPECT_DOUBLE_EQ(value("y"), -0.25);
  EXPECT_DOUBLE_EQ(value("theta"), 1.0);
  EXPECT_DOUBLE_EQ(value("torso_lift_joint"), 0.3);
  EXPECT_DOUBLE_EQ(value("r_elbow_flex_joint"), -2.124408);  // from the tucked state
  EXPECT_DOUBLE_EQ(value("r_wrist_roll_joint"), 0.5);        // joints come after states
  EXPECT_DOUBLE_EQ(value("l_shoulder_pan_joint"), 0.677);    // untucked
  // The base link lands where the scene says.
  const Pose& base = state.linkPose(robot->linkIndex("base_footprint"));
  EXPECT_NEAR(base.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(base.translation().y(), -0.25, 1e-12);
}

TEST(SceneRobot, UnknownNamesAreErrors) {
  auto robot = pr2Lite();
  RobotState state(robot);
  SceneRobotInit init;
  init.group_states = {{"right_arm", "waving"}};
  EXPECT_THROW(SceneBuilder().setRobotInit(init).build()->applyRobotInit(state), ModelError);
  init.group_states.clear();
  init.joints = {{"no_such_joint", 1.0}};
  EXPECT_THROW(SceneBuilder().setRobotInit(init).build()->applyRobotInit(state), ModelError);
  init.joints.clear();
  init.base = Eigen::Vector3d(0, 0, 0);
  init.base_group = "wheels";
  try {
    SceneBuilder().setRobotInit(init).build()->applyRobotInit(state);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'wheels'"), std::string::npos) << e.what();
  }
}

TEST(SceneRobot, AttachedObjectsFollowTheirLink) {
  auto robot = pr2Lite();
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  RobotState state(robot);
  scene->applyRobotInit(state);
  SceneState s(scene);
  const Pose link_T_can(Eigen::Translation3d(0.1, 0, 0));
  s.attach("can1", "r_gripper_palm_link", link_T_can);
  const int palm = robot->linkIndex("r_gripper_palm_link");
  EXPECT_TRUE(s.worldPose("can1", &state).isApprox(state.linkPose(palm) * link_T_can, 1e-12));
  state.setPosition("torso_lift_joint", 0.1);
  EXPECT_TRUE(s.worldPose("can1", &state).isApprox(state.linkPose(palm) * link_T_can, 1e-12));
  EXPECT_TRUE(s.worldPose("can1", nullptr).isApprox(s.pose("can1")));
  s.attach("can1", "no_such_link", link_T_can);
  EXPECT_THROW(s.worldPose("can1", &state), ModelError);
}

}  // namespace
}  // namespace refinery
