// The "spheres" collision plugin is conservative: its covers contain their shapes (every
// point of a box, cylinder or mesh hull lies in some sphere), and among MotionBenchMaker
// obstacles it never calls a Panda state free where FCL finds a link of the Panda's meshes
// in an obstacle. (VAMP's spherized Panda covers MotionBenchMaker's Panda, not the meshes
// of examples/models/panda: on 300 such states it misses 3 contacts FCL finds, which is
// why it is not checked here; examples/models/panda_spherized/PROVENANCE.md.)
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "plugin_worlds.h"
#include "refinery/moveit_yaml.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "sphere_cover.h"
#include "test_support.h"

namespace refinery {
namespace {

using detail::coverShapes;
using detail::CoverSphere;

bool covered(const std::vector<CoverSphere>& cover, const Eigen::Vector3d& p) {
  for (const auto& s : cover)
    if ((p - s.center).norm() <= s.radius + 1e-12) return true;
  return false;
}

TEST(SphereCover, EveryPointOfABoxACylinderAndAMeshHullIsInASphere) {
  Rng rng(7);
  Pose turned = Pose::Identity();
  turned.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  turned.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  const auto box = coverShapes({{Shape::box(0.3, 0.1, 0.05), turned}}, 0.02, 0.0);
  const auto can = coverShapes({{Shape::cylinder(0.04, 0.2), turned}}, 0.02, 0.0);
  auto mesh = std::make_shared<TriangleMesh>();  // a tetrahedron
  mesh->vertices = {{0, 0, 0}, {0.2, 0, 0}, {0, 0.1, 0}, {0, 0, 0.15}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto hull = coverShapes({{Shape::fromMesh(mesh), turned}}, 0.02, 0.0);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    ASSERT_TRUE(covered(box, turned * Eigen::Vector3d(0.15 * u.x(), 0.05 * u.y(), 0.025 * u.z())));
    const double angle = M_PI * u.x(), radius = 0.04 * std::sqrt(std::abs(u.y()));
    ASSERT_TRUE(covered(can, turned * Eigen::Vector3d(radius * std::cos(angle),
                                                      radius * std::sin(angle), 0.1 * u.z())));
    // A point of the tetrahedron: a convex combination of its corners.
    Eigen::Vector4d w(std::abs(u.x()), std::abs(u.y()), std::abs(u.z()), rng.uniform(0, 1));
    w /= w.sum();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) p += w[k] * mesh->vertices[static_cast<std::size_t>(k)];
    ASSERT_TRUE(covered(hull, turned * p));
  }
  // No sphere reaches more than (1 - 1/sqrt(3)) max_radius beyond the box's faces, and a
  // large box is not filled with small spheres (the inside takes large ones).
  const double slack = (1.0 - 1.0 / std::sqrt(3.0)) * 0.02;
  for (const auto& s : box) {
    const Eigen::Vector3d local = turned.inverse() * s.center;
    EXPECT_LE(std::abs(local.x()) + s.radius, 0.15 + slack + 1e-9);
    EXPECT_LE(std::abs(local.y()) + s.radius, 0.05 + slack + 1e-9);
    EXPECT_LE(std::abs(local.z()) + s.radius, 0.025 + slack + 1e-9);
  }
  const auto block = coverShapes({{Shape::box(0.6, 0.6, 0.3), Pose::Identity()}}, 0.02, 0.0);
  double largest = 0.0;
  for (const auto& s : block) largest = std::max(largest, s.radius);
  EXPECT_GT(largest, 0.05);
  EXPECT_LT(block.size(), 8788u);  // a uniform 2 cm grid takes 26 x 26 x 13 = 8788
  // A padded cover grows every sphere.
  EXPECT_NEAR(coverShapes({{Shape::sphere(0.1), Pose::Identity()}}, 0.02, 0.01)[0].radius, 0.11,
              1e-12);
}

/// The world bodies a link of the robot meets, by the world's report.
std::set<std::string> obstaclesHit(CollisionWorld& world, const RobotModel& robot) {
  CollisionReport report;
  world.inCollision(&report);
  std::set<std::string> hit;
  for (const Contact& c : report.contacts) {
    const bool a_link = robot.linkIndex(c.body_a) >= 0, b_link = robot.linkIndex(c.body_b) >= 0;
    if (a_link != b_link) hit.insert(a_link ? c.body_b : c.body_a);
  }
  return hit;
}

/// Random arm states in MotionBenchMaker's cage scene: every obstacle FCL finds a link of
/// the exact Panda in is found by `spheres` on `covering` (the same kinematics).
void expectNeverFreeWhereFclCollides(const std::filesystem::path& covering_urdf,
                                     const std::string& settings, int samples) {
  const auto examples = test::sourceDir() / "examples";
  auto exact = RobotModel::load(examples / "models/panda/panda.urdf");
  auto covering = RobotModel::load(covering_urdf);
  const auto scene =
      loadMoveItScene(examples / "motion/mbm_panda/sample/cage_panda/scene0001.yaml", exact.get());
  auto fcl = test::makePluginWorld("fcl", exact);
  auto spheres = test::makePluginWorld("spheres", covering, settings);
  RobotState exact_state(exact), covering_state(covering);
  fcl->setRobotState(exact_state);
  spheres->setRobotState(covering_state);
  populateCollisionWorld(SceneState(scene.scene), *fcl);
  populateCollisionWorld(SceneState(scene.scene), *spheres);
  Rng rng(3);
  int fcl_hits = 0;
  for (int i = 0; i < samples; ++i) {
    const Eigen::VectorXd q = test::randomPositions(*exact, rng);
    for (int v : exact->group("arm").variables) {
      const std::string& name = exact->variableNames()[static_cast<std::size_t>(v)];
      exact_state.setPosition(v, q[v]);
      covering_state.setPosition(name, q[v]);
    }
    fcl->setRobotState(exact_state);
    spheres->setRobotState(covering_state);
    const auto by_fcl = obstaclesHit(*fcl, *exact);
    if (by_fcl.empty()) continue;
    ++fcl_hits;
    const auto by_spheres = obstaclesHit(*spheres, *covering);
    for (const auto& obstacle : by_fcl)
      EXPECT_EQ(by_spheres.count(obstacle), 1u) << "state " << i << ": FCL finds " << obstacle;
  }
  EXPECT_GT(fcl_hits, samples / 10);  // the check saw many collisions
}

TEST(SphereCover, ItsOwnCoverOfThePandaMeshesIsNeverFreeWhereFclCollides) {
  expectNeverFreeWhereFclCollides(test::sourceDir() / "examples/models/panda/panda.urdf",
                                  "{max_radius: 0.02}", 300);
}

// The answer without a report (the planner's fast path: every robot sphere in one array,
// buffers reused from call to call) is the answer with one, state after state.
TEST(SphereCover, WithAndWithoutAReportTheVerdictIsTheSame) {
  const auto examples = test::sourceDir() / "examples";
  auto robot = RobotModel::load(examples / "models/panda_spherized/panda_spherized.urdf");
  const auto scene =
      loadMoveItScene(examples / "motion/mbm_panda/sample/cage_panda/scene0001.yaml", robot.get());
  auto spheres = test::makePluginWorld("spheres", robot);
  RobotState state(robot);
  spheres->setRobotState(state);
  populateCollisionWorld(SceneState(scene.scene), *spheres);
  Rng rng(5);
  int collisions = 0;
  for (int i = 0; i < 400; ++i) {
    state.setPositions(test::randomPositions(*robot, rng));
    spheres->setRobotState(state);
    CollisionReport report;
    const bool fast = spheres->inCollision();
    const bool reported = spheres->inCollision(&report);
    ASSERT_EQ(fast, reported) << "state " << i;
    ASSERT_EQ(reported, !report.contacts.empty()) << "state " << i;
    collisions += reported ? 1 : 0;
  }
  EXPECT_GT(collisions, 40);
  EXPECT_LT(collisions, 360);
}

}  // namespace
}  // namespace refinery
