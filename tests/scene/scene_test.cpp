// Scenes: the example file, meshes relative to the scene file, the builder, SceneState.
#include <gtest/gtest.h>

#include <cmath>

#include "refinery/error.h"
#include "refinery/scene.h"
#include "robot/temp_files.h"
#include "test_support.h"

namespace refinery {
namespace {

const Shape& onlyShape(const SceneBody& body) {
  return body.shapes.at(0).shape;
}

TEST(Scene, PaperTableExampleHasThePapersDimensions) {
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  const SceneBody& table = scene->body("table");
  EXPECT_EQ(table.kind, BodyKind::Table);
  ASSERT_TRUE(table.surface.has_value());
  EXPECT_NEAR((table.pose * table.surface->origin).translation().z(), 0.6 + 0.2, 1e-12);
  EXPECT_EQ(table.surface->size, Eigen::Vector2d(0.65, 1.5));
  ASSERT_EQ(table.shapes.size(), 5u);  // top and four legs
  EXPECT_EQ(table.shapes[0].shape.box_size, Eigen::Vector3d(0.65, 1.5, 0.2));
  EXPECT_NEAR(table.shapes[0].origin.translation().z(), 0.7, 1e-12);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_NEAR(table.shapes[i].shape.box_size.z(), 0.6, 1e-12);

  const SceneBody& can = scene->body("can1");
  EXPECT_EQ(can.kind, BodyKind::Movable);
  EXPECT_EQ(onlyShape(can).type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(onlyShape(can).radius, 0.05);
  EXPECT_DOUBLE_EQ(onlyShape(can).length, 0.25);
  EXPECT_NEAR(can.pose.translation().z(), 0.8 + 0.125, 1e-12);  // standing on the top
  EXPECT_EQ(scene->bodyNames(BodyKind::Movable),
            (std::vector<std::string>{"can1", "obstruction1", "obstruction2"}));

  const SceneRegion& putdown = scene->region("putdown");
  EXPECT_EQ(putdown.on, "table");
  EXPECT_EQ(putdown.color, Eigen::Vector4d(1, 0, 0, 1));
  EXPECT_NEAR(putdown.pose.translation().z(), 0.8, 1e-12);
  EXPECT_TRUE(putdown.contains(Eigen::Vector3d(0.95 + 0.07, -0.5, 0.8)));
  EXPECT_FALSE(putdown.contains(Eigen::Vector3d(0.95 + 0.09, -0.5, 0.8)));

  const SceneRobotInit& robot = scene->robotInit();
  ASSERT_TRUE(robot.base.has_value());
  // 1 m from the table centre, torso lifted 0.3 m.
  EXPECT_NEAR((table.pose.translation().head<2>() - robot.base->head<2>()).norm(), 1.0, 1e-12);
  ASSERT_TRUE(robot.torso.has_value());
  EXPECT_DOUBLE_EQ(*robot.torso, 0.3);
  EXPECT_EQ(scene->sourceFile().filename(), "paper_table.yaml");
}

TEST(Scene, MeshFileIsRelativeToTheSceneFile) {
  test::TempDir dir;
  // A 0.2 cube, its frame at the bottom face's centre.
  dir.write("meshes/cube.obj",
            "v -0.1 -0.1 0\nv 0.1 -0.1 0\nv 0.1 0.1 0\nv -0.1 0.1 0\n"
            "v -0.1 -0.1 0.2\nv 0.1 -0.1 0.2\nv 0.1 0.1 0.2\nv -0.1 0.1 0.2\n"
            "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  const auto file = dir.write("scenes/s.yaml", R"(
tables:
  - {name: t, position: [0, 0], top: [1, 1], thickness: 0.1, height: 0.5}
objects:
  - name: cube
    shape: {type: mesh, file: ../meshes/cube.obj, scale: 2.0}
    on: t
    position: [0.1, 0.2]
)");
  auto scene = Scene::load(file);
  const SceneBody& cube = scene->body("cube");
  ASSERT_EQ(onlyShape(cube).type, Shape::Type::Mesh);
  ASSERT_TRUE(onlyShape(cube).mesh);
  EXPECT_EQ(onlyShape(cube).mesh->triangles.size(), 12u);
  double top = -1;
  for (const auto& v : onlyShape(cube).mesh->vertices) top = std::max(top, v.z());
  EXPECT_NEAR(top, 0.4, 1e-6);                          // scaled by 2
  EXPECT_NEAR(cube.pose.translation().z(), 0.6, 1e-6);  // its bottom on the top surface
  EXPECT_NEAR(cube.pose.translation().y(), 0.2, 1e-12);
}

TEST(Scene, BuilderMakesScenesInCode) {
  SceneBuilder b;
  TableSpec spec;
  b.addTable("table", spec, Pose(Eigen::Translation3d(1, 0, 0)));
  const Shape can = Shape::cylinder(0.05, 0.25);
  b.addMovable("can", can, b.poseOn("table", can, 1.0, 0.1));
  b.addFixed("post", Shape::box(0.04, 0.04, 0.4),
             b.poseOn("table", Shape::box(0.04, 0.04, 0.4), 1.1, -0.2));
  b.addRegionOn("target", "table", 0.9, -0.4, Eigen::Vector2d(0.1, 0.1));
  SceneRobotInit init;
  init.torso = 0.3;
  b.setRobotInit(init);
  auto scene = b.build();
  EXPECT_NEAR(scene->body("can").pose.translation().z(), 0.925, 1e-12);
  EXPECT_NEAR(scene->body("post").pose.translation().z(), 0.8 + 0.2, 1e-12);
  EXPECT_EQ(scene->body("post").kind, BodyKind::Fixed);
  EXPECT_NEAR(scene->region("target").pose.translation().z(), 0.8, 1e-12);
  EXPECT_TRUE(scene->sourceFile().empty());

  EXPECT_THROW(b.addMovable("can", can, Pose::Identity()), ConfigError);
  EXPECT_THROW(b.addMovable("target", can, Pose::Identity()), ConfigError);  // a region's name
  EXPECT_THROW(b.addMovable("bad", Shape::cylinder(-1, 1), Pose::Identity()), ConfigError);
  Pose nan = Pose::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_THROW(b.addMovable("nan", can, nan), ConfigError);
  EXPECT_THROW(b.poseOn("can", can, 0, 0), ConfigError);  // not a table
  TableSpec thin = spec;
  thin.thickness = 0.0;
  EXPECT_THROW(b.addTable("t2", thin, Pose::Identity()), ConfigError);
  // A scene already built does not change when the builder goes on.
  b.addMovable("can2", can, Pose::Identity());
  EXPECT_EQ(scene->bodyIndex("can2"), -1);
}

TEST(SceneState, MovesOnlyMovableObjectsAndRemembersAttachments) {
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  SceneState state(scene);
  EXPECT_TRUE(state.pose("can1").isApprox(scene->body("can1").pose));
  Pose moved = Pose::Identity();
  moved.translation() = Eigen::Vector3d(1, 0.5, 0.925);
  state.setPose("can1", moved);
  EXPECT_TRUE(state.pose("can1").isApprox(moved));
  EXPECT_NEAR(scene->body("can1").pose.translation().y(), 0.0, 1e-12);  // the scene is unchanged
  EXPECT_THROW(state.setPose("table", moved), Error);
  EXPECT_THROW(state.pose("nothing"), ConfigError);

  EXPECT_EQ(state.attachment("can1"), nullptr);
  state.attach("can1", "r_gripper_palm_link", Pose(Eigen::Translation3d(0.1, 0, 0)));
  ASSERT_NE(state.attachment("can1"), nullptr);
  EXPECT_EQ(state.attachment("can1")->link, "r_gripper_palm_link");
  EXPECT_EQ(state.heldBy("r_gripper_palm_link"), "can1");
  EXPECT_THROW(state.attach("table", "r_gripper_palm_link", Pose::Identity()), Error);
  SceneState copy = state;  // a value: copies are independent
  copy.detach("can1", moved);
  EXPECT_NE(state.attachment("can1"), nullptr);
  EXPECT_EQ(copy.attachment("can1"), nullptr);
  EXPECT_EQ(copy.heldBy("r_gripper_palm_link"), "");
  EXPECT_THROW(copy.detach("can1", moved), Error);
}

}  // namespace
}  // namespace refinery
