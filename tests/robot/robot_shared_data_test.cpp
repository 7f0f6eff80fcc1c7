// The real robots of ../shared/data: PR2 (STL + DAE meshes, its SRDF with 871 disabled
// pairs), PR2 with an XML comment holding "--", the Franka Panda (package://meshes/...
// relative to the URDF), and Drake's simplified PR2 (OBJ, default XML namespace, textures
// that are not there).
#include <gtest/gtest.h>

#include <algorithm>

#include "../support/test_support.h"
#include "refinery/arms.h"
#include "refinery/error.h"
#include "refinery/mesh_io.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "temp_files.h"

namespace refinery {
namespace {

std::filesystem::path robots() {
  return test::sharedDataDir() / "robots";
}

std::size_t meshShapes(const RobotModel& model) {
  std::size_t n = 0;
  for (const auto& link : model.links())
    for (const auto& s : link.collision)
      if (s.shape.type == Shape::Type::Mesh && s.shape.mesh && !s.shape.mesh->triangles.empty())
        ++n;
  return n;
}

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  return box;
}

TEST(SharedRobots, Pr2WithSrdf) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model = RobotModel::load(robots() / "pr2" / "pr2.urdf");
  EXPECT_EQ(model->name(), "pr2");
  EXPECT_EQ(model->disabledPairCount(), 871u);
  EXPECT_EQ(model->group("left_arm").variables.size(), 7u);
  EXPECT_EQ(model->group("base").variables.size(), 3u);
  EXPECT_EQ(model->group("whole_body").variables.size(), 18u);  // base 3 + arms 14 + torso
  EXPECT_EQ(model->endEffectors().size(), 2u);
  EXPECT_EQ(model->groupState("left_arm", "tuck_left_arm").size(), 7u);
  EXPECT_GT(meshShapes(*model), 30u);
  const int a = model->linkIndex("base_link");
  const int b = model->linkIndex("l_shoulder_pan_link");
  ASSERT_GE(a, 0);
  EXPECT_FALSE(model->collisionAllowed(a, b));  // disabled in the SRDF
  EXPECT_TRUE(model->collisionAllowed(model->linkIndex("l_gripper_palm_link"),
                                      model->linkIndex("r_gripper_palm_link")));
  // The SRDF's planar virtual joint puts odom_combined at the root.
  EXPECT_EQ(model->links()[0].name, "odom_combined");
  RobotState state(model);
  state.setPosition("world_joint/x", 2.0);
  EXPECT_NEAR(state.linkPose(model->linkIndex("base_footprint")).translation().x(), 2.0, 1e-12);
}

// MoveIt's PR2 SRDF, unmodified: its end effectors name no parent_group and its arm chains
// end at the wrists. The arms are the shortest chains there (not *_arm_and_torso), and the
// tool frame is the gripper's r/l_gripper_tool_frame.
TEST(SharedRobots, Pr2ArmsFromMoveItSrdf) {
  REFINERY_REQUIRE_SHARED_DATA();
  RobotLoadOptions options;
  options.load_meshes = false;
  const auto model = RobotModel::load(robots() / "pr2" / "pr2.urdf", options);
  const std::vector<ArmInfo> arms = findArms(*model);
  ASSERT_EQ(arms.size(), 2u);
  for (const auto& [arm, side] : {std::pair{arms[0], "r"}, std::pair{arms[1], "l"}}) {
    EXPECT_EQ(arm.group, std::string(side == std::string("r") ? "right" : "left") + "_arm");
    EXPECT_EQ(arm.tip_link, std::string(side) + "_gripper_tool_frame");
    EXPECT_EQ(arm.gripper_group,
              std::string(side == std::string("r") ? "right" : "left") + "_gripper");
    EXPECT_NE(std::find(arm.hand_links.begin(), arm.hand_links.end(),
                        std::string(side) + "_gripper_l_finger_tip_link"),
              arm.hand_links.end());
    EXPECT_EQ(std::find(arm.hand_links.begin(), arm.hand_links.end(),
                        std::string(side) + "_wrist_roll_link"),
              arm.hand_links.end())
        << "the wrist is not part of the hand";
  }
}

// An SRDF without end effectors: the error names the SRDF and shows the element to add.
TEST(SharedRobots, NoEndEffectorShowsTheElementToAdd) {
  REFINERY_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const auto srdf = dir.write("panda.srdf", R"(<robot name="panda">
  <group name="arm"><chain base_link="panda_link0" tip_link="panda_link8"/></group>
</robot>)");
  RobotLoadOptions options;
  options.srdf = srdf;
  options.load_meshes = false;
  const auto model = RobotModel::load(robots() / "franka_panda" / "panda.urdf", options);
  try {
    findArms(*model);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(srdf.string()), std::string::npos) << m;
    EXPECT_NE(m.find("<end_effector name=\"arm_eef\" parent_link=\"panda_link8\""),
              std::string::npos)
        << m;
  }
}

TEST(SharedRobots, Pr2ModifiedWithDoubleDashComment) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model = RobotModel::load(robots() / "pr2" / "pr2_modified.urdf");
  EXPECT_GE(model->variableIndex("x"), 0);
  EXPECT_GE(model->variableIndex("theta"), 0);
  EXPECT_GT(meshShapes(*model), 30u);
}

TEST(SharedRobots, PandaPackageUrisRelativeToUrdf) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model = RobotModel::load(robots() / "franka_panda" / "panda.urdf");
  EXPECT_GE(meshShapes(*model), 10u);
  EXPECT_GE(model->variableCount(), 7);
}

TEST(SharedRobots, DrakePr2WithNamespaceAndMissingTextures) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model =
      RobotModel::load(robots() / "pr2_simplified_drake" / "urdf" / "pr2_simplified.urdf");
  EXPECT_GT(meshShapes(*model), 20u);
  EXPECT_GE(model->linkIndex("l_gripper_palm_link"), 0);
}

TEST(SharedRobots, KukaIiwaStlMeshes) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model = RobotModel::load(robots() / "kuka_iiwa" / "model.urdf");
  EXPECT_EQ(model->variableCount(), 7);
  EXPECT_GE(meshShapes(*model), 7u);
}

// The PR2's DAE files say Y_UP but are Z-up: read as ROS does, a DAE mesh has the same
// bounding box as the STL made from it.
TEST(SharedRobots, DaeIsNotRotatedByItsUpAxis) {
  REFINERY_REQUIRE_SHARED_DATA();
  for (const char* part : {"shoulder_v0/shoulder_pan", "upper_arm_v0/upper_arm",
                           "forearm_v0/forearm", "gripper_v0/gripper_palm"}) {
    const auto dae = loadMesh(robots() / "pr2" / "meshes" / (std::string(part) + ".dae"));
    const auto stl = loadMesh(robots() / "pr2" / "meshes" / (std::string(part) + ".stl"));
    const Eigen::AlignedBox3d a = bounds(*dae);
    const Eigen::AlignedBox3d b = bounds(*stl);
    EXPECT_LT((a.min() - b.min()).norm(), 0.01)
        << part << ": " << a.min().transpose() << " vs " << b.min().transpose();
    EXPECT_LT((a.max() - b.max()).norm(), 0.01)
        << part << ": " << a.max().transpose() << " vs " << b.max().transpose();
  }
}

TEST(SharedRobots, UppercaseStlAndScale) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto file = robots() / "pr2" / "meshes" / "sensors" / "kinect_prosilica_v0" /
                    "68-04546_Kinect_Sensor--coarse.STL";
  const auto mesh = loadMesh(file);
  EXPECT_GT(mesh->triangles.size(), 10u);
  const auto scaled = loadMesh(file, Eigen::Vector3d(2.0, 1.0, 0.5));
  const Eigen::AlignedBox3d a = bounds(*mesh);
  const Eigen::AlignedBox3d b = bounds(*scaled);
  EXPECT_NEAR(b.sizes().x(), 2.0 * a.sizes().x(), 1e-9);
  EXPECT_NEAR(b.sizes().z(), 0.5 * a.sizes().z(), 1e-9);
}

TEST(SharedRobots, MeshUriResolutionThroughSearchPath) {
  REFINERY_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const auto urdf = dir.write("elsewhere.urdf", R"(<robot name="r"><link name="a">
    <collision><geometry><mesh filename="package://pr2_description/meshes/base_v0/base_L.stl" scale="0.5 0.5 0.5"/></geometry></collision>
    </link></robot>)");
  EXPECT_THROW(RobotModel::load(urdf), ModelError);
  RobotLoadOptions options;
  options.mesh_search_path = {robots() / "pr2"};
  const auto model = RobotModel::load(urdf, options);
  ASSERT_EQ(model->links()[0].collision.size(), 1u);
  const auto& mesh = *model->links()[0].collision[0].shape.mesh;
  const auto full = loadMesh(robots() / "pr2" / "meshes" / "base_v0" / "base_L.stl");
  EXPECT_NEAR(bounds(mesh).sizes().x(), 0.5 * bounds(*full).sizes().x(), 1e-9);
}

}  // namespace
}  // namespace refinery
