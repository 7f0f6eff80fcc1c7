// The MoveIt PlanningScene and MotionPlanRequest readers (refinery/moveit_yaml.h): both of
// MoveIt's YAML spellings of points and shapes, frames through fixed transforms and robot
// links, and every refusal located at its file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "refinery/error.h"
#include "refinery/moveit_yaml.h"
#include "refinery/robot_model.h"
#include "test_support.h"

namespace refinery {
namespace {

std::shared_ptr<const RobotModel> panda() {
  static auto robot = RobotModel::load(test::sourceDir() / "examples/models/panda/panda.urdf");
  return robot;
}

MoveItScene scene(const std::string& yaml) {
  return readMoveItScene(YAML::Load(yaml), "scene.yaml", panda().get());
}
MoveItRequest request(const std::string& yaml) {
  return readMoveItRequest(YAML::Load(yaml), "request.yaml", panda().get());
}

/// The message of the ConfigError `f` throws ("" when it throws none).
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MoveItScene, ReadsPrimitivesInBothSpellingsAndPlacesThemThroughFixedFrames) {
  const MoveItScene s = scene(R"(
name: shelf
fixed_frame_transforms:
  - header: {frame_id: panda_link0}
    child_frame_id: shelf
    transform: {translation: [1, 0, 0.5], rotation: {x: 0, y: 0, z: 0.7071068, w: 0.7071068}}
world:
  collision_objects:
    - header: {frame_id: shelf}
      id: board
      primitives: [{type: box, dimensions: [0.4, 0.8, 0.03]}]
      primitive_poses: [{position: {x: 0.1, y: 0, z: 0}, orientation: [0, 0, 0, 2]}]
    - id: can
      primitives: [{type: 3, dimensions: [0.14, 0.03]}, {type: sphere, dimensions: [0.05]}]
      primitive_poses: [{position: [0.5, 0, 1]}, {position: [0.5, 0, 1.1]}]
)");
  EXPECT_EQ(s.name, "shelf");
  const SceneBody& board = s.scene->body("board");
  EXPECT_EQ(board.kind, BodyKind::Fixed);
  // The shelf frame turns 90 degrees about z: the board's offset along its x is world y.
  const Eigen::Vector3d centre = board.pose * board.shapes[0].origin.translation();
  EXPECT_NEAR(centre.x(), 1.0, 1e-6);
  EXPECT_NEAR(centre.y(), 0.1, 1e-6);
  EXPECT_NEAR(centre.z(), 0.5, 1e-6);
  const SceneBody& can = s.scene->body("can");
  ASSERT_EQ(can.shapes.size(), 2u);
  EXPECT_EQ(can.shapes[0].shape.type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(can.shapes[0].shape.length, 0.14);  // MoveIt: [height, radius]
  EXPECT_DOUBLE_EQ(can.shapes[0].shape.radius, 0.03);
  EXPECT_EQ(can.shapes[1].shape.type, Shape::Type::Sphere);
}

TEST(MoveItScene, PlacesAnObjectOnARobotLinkWhereTheRobotStateHasIt) {
  const MoveItScene s = scene(R"(
robot_state:
  joint_state: {name: [panda_joint1], position: [1.5707963]}
world:
  collision_objects:
    - header: {frame_id: panda_link1}
      id: tag
      pose: {position: [0.2, 0, 0]}
      primitives: [{type: box, dimensions: [0.01, 0.01, 0.01]}]
      primitive_poses: [{}]
)");
  ASSERT_EQ(s.robot_joints.size(), 1u);
  const SceneBody& tag = s.scene->body("tag");
  // panda_link1 turned by joint1 = pi/2: its x axis is world y.
  EXPECT_NEAR(tag.pose.translation().x(), 0.0, 1e-6);
  EXPECT_NEAR(tag.pose.translation().y(), 0.2, 1e-6);
}

TEST(MoveItScene, ReadsAMesh) {
  const MoveItScene s = scene(R"(
world:
  collision_objects:
    - id: wedge
      meshes:
        - vertices: [[0, 0, 0], [1, 0, 0], {x: 0, y: 1, z: 0}, [0, 0, 1]]
          triangles: [{vertex_indices: [0, 1, 2]}, {vertex_indices: [0, 1, 3]}]
      mesh_poses: [{position: [1, 1, 0]}]
)");
  const SceneBody& wedge = s.scene->body("wedge");
  ASSERT_EQ(wedge.shapes[0].shape.type, Shape::Type::Mesh);
  EXPECT_EQ(wedge.shapes[0].shape.mesh->triangles.size(), 2u);
}

TEST(MoveItScene, RefusesWhatItCannotHoldWithItsLocation) {
  EXPECT_EQ(errorOf([] {
              scene(
                  "world:\n  collision_objects:\n    - id: a\n      primitives: [{type: cone, "
                  "dimensions: [1, 1]}]\n      primitive_poses: [{}]\n");
            }),
            "scene.yaml:4:27: world.collision_objects[0].primitives[0].type: a cone is not "
            "supported (box, sphere, cylinder, or a mesh)");
  EXPECT_NE(
      errorOf([] {
        scene(
            "world:\n  collision_objects:\n    - id: a\n      header: {frame_id: nowhere}\n      "
            "primitives: [{type: box, dimensions: [1, 1, 1]}]\n      primitive_poses: [{}]\n");
      }).find("scene.yaml:4:26: world.collision_objects[0].header.frame_id: no frame 'nowhere'"),
      std::string::npos);
  EXPECT_NE(errorOf([] {
              scene(
                  "world:\n  collision_objects:\n    - id: a\n      primitives: [{type: box, "
                  "dimensions: [1, 1]}]\n      primitive_poses: [{}]\n");
            }).find("a box has 3 dimensions [x, y, z], got 2"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              scene(
                  "world:\n  collision_objects:\n    - id: a\n      primitives: [{type: box, "
                  "dimensions: [1, 1, 1]}]\n      primitive_poses: []\n");
            }).find("0 poses for 1 primitives"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] {
        scene(
            "world:\n  collision_objects:\n    - id: a\n      primitives: [{type: box, dimensions: "
            "[1, 1, 1]}]\n      primitive_poses: [{orientation: [0, 0, 0, 0]}]\n");
      }).find("a zero quaternion is no orientation"),
      std::string::npos);
  EXPECT_NE(errorOf([] {
              scene("robot_state:\n  attached_collision_objects: [{object: {id: x}}]\n");
            }).find("robot_state.attached_collision_objects: is not supported"),
            std::string::npos);
  EXPECT_NE(errorOf([] { scene("wrold: {}\n"); }).find("unknown key 'wrold'"), std::string::npos);
  EXPECT_NE(errorOf([] {
              scene("robot_state: {joint_state: {name: [elbow], position: [1]}}\n");
            }).find("robot 'panda' has no joint 'elbow'"),
            std::string::npos);
}

TEST(MoveItScene, TakesMotionBenchMakersRobotStateAndRefusesAMovedRoot) {
  // MotionBenchMaker names the fixed virtual joint at the identity and the mimic finger.
  const MoveItScene s = scene(R"(
robot_state:
  joint_state:
    name: [panda_joint1, panda_finger_joint1, panda_finger_joint2]
    position: [0.3, 0.04, 0.04]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
)");
  ASSERT_EQ(s.robot_joints.size(), 2u);  // panda_finger_joint2 follows panda_finger_joint1
  EXPECT_EQ(s.robot_joints[1].first, "panda_finger_joint1");
  EXPECT_NE(errorOf([] {
              scene(
                  "robot_state:\n  multi_dof_joint_state:\n    joint_names: [virtual_joint]\n"
                  "    transforms: [{translation: [1, 0, 0], rotation: [0, 0, 0, 1]}]\n");
            })
                .find("scene.yaml:4:18: robot_state.multi_dof_joint_state.transforms[0]: multi-DOF "
                      "joint values other than the identity are not supported"),
            std::string::npos);
}

TEST(MoveItRequest, ReadsTheGroupStartAndJointGoal) {
  const MoveItRequest r = request(R"(
group_name: panda_arm
planner_id: RRTConnect
allowed_planning_time: 2.5
num_planning_attempts: 1
start_state: {joint_state: {name: [panda_joint1, panda_joint2], position: [0.1, 0.2]}}
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 0.5, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1}
    position_constraints: []
path_constraints: {}
trajectory_constraints: {constraints: []}
)");
  EXPECT_EQ(r.group_name, "panda_arm");
  EXPECT_EQ(r.planner_id, "RRTConnect");
  EXPECT_DOUBLE_EQ(r.allowed_planning_time, 2.5);
  ASSERT_EQ(r.start_joints.size(), 2u);
  EXPECT_DOUBLE_EQ(r.start_joints[1].second, 0.2);
  ASSERT_EQ(r.goal_joints.size(), 1u);
  EXPECT_EQ(r.goal_joints[0].first, "panda_joint1");
  EXPECT_DOUBLE_EQ(r.goal_joints[0].second, 0.5);
}

TEST(MoveItRequest, RefusesGoalsItCannotPlanWithTheirLocation) {
  EXPECT_NE(
      errorOf([] { request("goal_constraints: []\n"); }).find("missing required key 'group_name'"),
      std::string::npos);
  EXPECT_NE(errorOf([] {
              request("group_name: a\ngoal_constraints: []\n");
            }).find("request.yaml:2:19: goal_constraints: needs one set of joint constraints"),
            std::string::npos);
  EXPECT_NE(
      errorOf([] {
        request("group_name: a\ngoal_constraints:\n  - position_constraints: [{link_name: x}]\n");
      }).find("goal_constraints[0].position_constraints: is not supported"),
      std::string::npos);
  EXPECT_NE(errorOf([] {
              request(
                  "group_name: a\ngoal_constraints:\n  - joint_constraints: [{joint_name: "
                  "panda_joint1}]\n");
            }).find("missing required key 'position'"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              request(
                  "group_name: a\ntrajectory_constraints: {constraints: [{name: "
                  "x}]}\ngoal_constraints:\n  - joint_constraints: [{joint_name: panda_joint1, "
                  "position: 0}]\n");
            }).find("trajectory_constraints.constraints: is not supported"),
            std::string::npos);
}

}  // namespace
}  // namespace refinery
