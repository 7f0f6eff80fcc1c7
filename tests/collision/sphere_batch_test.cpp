// The "spheres" plugin's many-states-at-once check (firstCollidingState): its float SIMD
// kinematics place every link where RobotModel::forwardKinematics does, to well under the
// 1e-5 m it allows for rounding; a base that moves (planar joint) falls back to one state
// at a time; and in MotionBenchMaker's cage and bookshelf, with spheres of VAMP's Panda,
// batches of states give the answers the states give one at a time.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "batch_kinematics.h"
#include "plugin_worlds.h"
#include "refinery/moveit_yaml.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_robots.h"
#include "test_support.h"

namespace refinery {
namespace {

using detail::BatchKinematics;
using detail::FloatBatch;
using detail::kLanes;
using detail::LanePose;

/// The largest distance, over every moved link and lane, between the lanes' link origins
/// and unit axes and those of forwardKinematics, for random values of `variables`.
double worstLaneError(const RobotModel& robot, const std::vector<int>& variables, Rng& rng) {
  const BatchKinematics kin(robot, variables);
  EXPECT_TRUE(kin.supported());
  RobotState base(std::shared_ptr<const RobotModel>(&robot, [](const RobotModel*) {}));
  base.setPositions(test::randomPositions(robot, rng));
  std::vector<Eigen::VectorXd> lane_q(kLanes);
  std::vector<FloatBatch> lanes(variables.size());
  alignas(64) float column[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) {
    lane_q[l] = base.positions();
    const Eigen::VectorXd other = test::randomPositions(robot, rng);
    for (int v : variables) lane_q[l][v] = other[v];
  }
  for (std::size_t i = 0; i < variables.size(); ++i) {
    for (std::size_t l = 0; l < kLanes; ++l)
      column[l] = static_cast<float>(lane_q[l][variables[i]]);
    lanes[i] = FloatBatch::load_aligned(column);
  }
  std::vector<LanePose> out;
  kin.compute(lanes, base.linkPoses(), base.positions(), out);
  double worst = 0.0;
  int moved = 0;
  for (std::size_t l = 0; l < kLanes; ++l) {
    std::vector<Pose> exact;
    robot.forwardKinematics(lane_q[l], exact);
    for (std::size_t link = 0; link < exact.size(); ++link) {
      if (!kin.moves(static_cast<int>(link))) continue;
      ++moved;
      alignas(64) float r[9][kLanes], t[3][kLanes];
      for (int k = 0; k < 9; ++k) out[link].r[k].store_aligned(r[k]);
      for (int k = 0; k < 3; ++k) out[link].t[k].store_aligned(t[k]);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(t[i][l] - exact[link].translation()[i]));
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(r[3 * i + k][l] - exact[link].linear()(i, k)));
      }
    }
  }
  EXPECT_GT(moved, 0);
  return worst;
}

TEST(SphereBatch, LaneKinematicsPlaceEveryLinkWhereForwardKinematicsDoes) {
  Rng rng(11);
  const auto examples = test::sourceDir() / "examples/models";
  // The Panda's arm, and its fingers (one a mimic of the other) with it.
  auto panda = RobotModel::load(examples / "panda/panda.urdf");
  std::vector<int> arm = panda->group("arm").variables;
  std::vector<int> arm_and_fingers = arm;
  arm_and_fingers.push_back(panda->variableIndex("panda_finger_joint1"));
  // pr2_lite's right arm, the base and torso where a random state puts them (the joints
  // above the arm come from the state, the arm's from the lanes).
  auto pr2 = RobotModel::load(test::pr2LiteUrdf());
  for (int trial = 0; trial < 20; ++trial) {
    EXPECT_LT(worstLaneError(*panda, arm, rng), 1e-5);
    EXPECT_LT(worstLaneError(*panda, arm_and_fingers, rng), 1e-5);
    EXPECT_LT(worstLaneError(*pr2, pr2->group("right_arm").variables, rng), 1e-5);
    // Its base (prismatic x and y, revolute theta): the whole robot in lanes.
    EXPECT_LT(worstLaneError(*pr2, pr2->group("base").variables, rng), 1e-5);
  }
}

/// Batches of random arm states in a MotionBenchMaker scene: the index of the first
/// colliding one equals what one state at a time finds.
void expectBatchesAgree(const std::string& scene_file, const std::string& robot_dir,
                        const std::string& group) {
  const auto examples = test::sourceDir() / "examples";
  auto robot = RobotModel::load(examples / "models" / robot_dir / (robot_dir + ".urdf"));
  const auto scene =
      loadMoveItScene(examples / "motion/mbm_panda/sample" / scene_file, robot.get());
  auto spheres = test::makePluginWorld("spheres", robot);
  RobotState state(robot);
  spheres->setRobotState(state);
  populateCollisionWorld(SceneState(scene.scene), *spheres);
  const std::vector<int>& variables = robot->group(group).variables;
  Rng rng(5);
  const int count = 600;
  Eigen::MatrixXd columns(static_cast<Eigen::Index>(variables.size()), count);
  std::vector<bool> alone(count);
  for (int c = 0; c < count; ++c) {
    const Eigen::VectorXd q = test::randomPositions(*robot, rng);
    for (std::size_t i = 0; i < variables.size(); ++i) {
      columns(static_cast<Eigen::Index>(i), c) = q[variables[i]];
      state.setPosition(variables[i], q[variables[i]]);
    }
    spheres->setRobotState(state);
    alone[static_cast<std::size_t>(c)] = spheres->inCollision();
  }
  const auto hits = std::count(alone.begin(), alone.end(), true);
  EXPECT_GT(hits, count / 20);
  EXPECT_LT(hits, count - count / 20);
  for (const int length : {1, 5, 13}) {
    for (int from = 0; from + length <= count; from += length) {
      long expected = -1;
      for (int k = 0; k < length && expected < 0; ++k)
        if (alone[static_cast<std::size_t>(from + k)]) expected = k;
      ASSERT_EQ(spheres->firstCollidingState(state, variables, columns.middleCols(from, length)),
                expected)
          << scene_file << ": columns " << from << " .. " << from + length - 1;
    }
  }
}

TEST(SphereBatch, BatchesAnswerAsOneStateAtATimeInTheCageAndTheBookshelf) {
  expectBatchesAgree("cage_panda/scene0001.yaml", "panda_spherized", "panda_arm");
  expectBatchesAgree("bookshelf_tall_panda/scene0001.yaml", "panda_spherized", "panda_arm");
  // The plugin's own covers of the Panda's meshes (many more spheres per link).
  expectBatchesAgree("bookshelf_small_panda/scene0002.yaml", "panda", "arm");
}

// The real PR2's base is one planar joint (the SRDF's virtual joint): it does not move in
// lanes, and its states are checked one at a time, with the same answers.
TEST(SphereBatch, APlanarBaseFallsBackToOneStateAtATime) {
  auto robot = RobotModel::load(test::sourceDir() / "examples/models/pr2/pr2.urdf");
  EXPECT_FALSE(BatchKinematics(*robot, robot->group("base").variables).supported());
  auto spheres = test::makePluginWorld("spheres", robot);
  RobotState state(robot);
  spheres->setRobotState(state);
  PlacedShape wall;
  wall.shape = Shape::box(0.2, 4.0, 2.0);
  Pose at = Pose::Identity();
  at.translation() = Eigen::Vector3d(1.5, 0.0, 1.0);
  spheres->addObject("wall", {wall}, at);
  const std::vector<int>& base = robot->group("base").variables;
  Eigen::MatrixXd columns = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(base.size()), 6);
  for (int c = 0; c < 6; ++c) columns(0, c) = 0.3 * c;  // driving towards the wall
  // The 2 cm covers of the arms' meshes overlap at the shoulders and elbows; those pairs
  // do not change as the base drives, and are let be.
  CollisionReport report;
  spheres->inCollision(&report);
  for (const auto& c : report.contacts) spheres->setCollisionAllowed(c.body_a, c.body_b, true);
  ASSERT_FALSE(spheres->inCollision());
  const long first = spheres->firstCollidingState(state, base, columns);
  ASSERT_GT(first, 0);
  for (int c = 0; c < 6; ++c) {
    state.setPosition(base[0], columns(0, c));
    spheres->setRobotState(state);
    EXPECT_EQ(spheres->inCollision(), c >= first) << "x = " << columns(0, c);
  }
}

}  // namespace
}  // namespace refinery

namespace refinery {
namespace {

// Motion after motion of one group, what the group does not move is placed and checked
// once; an object that moves, or another variable of the state, is seen at the next call.
TEST(SphereBatch, WhatTheGroupDoesNotMoveIsPlacedAgainWhenItChanges) {
  auto robot = RobotModel::load(test::pr2LiteUrdf());
  auto spheres = test::makePluginWorld("spheres", robot);
  RobotState state(robot);
  spheres->setRobotState(state);
  const std::vector<int>& right = robot->group("right_arm").variables;
  const std::vector<int>& left = robot->group("left_arm").variables;
  const int left_gripper = robot->linkIndex("l_gripper_palm_link");
  ASSERT_GE(left_gripper, 0);
  // A box around the left gripper (an arm the batch does not vary).
  PlacedShape box;
  box.shape = Shape::box(0.05, 0.05, 0.05);
  spheres->addObject("box", {box},
                     Pose(Eigen::Translation3d(state.linkPose(left_gripper).translation())));
  const Eigen::MatrixXd columns = state.groupPositions(robot->group("right_arm")).replicate(1, 3);
  EXPECT_EQ(spheres->firstCollidingState(state, right, columns), 0);
  EXPECT_EQ(spheres->firstCollidingState(state, right, columns), 0);  // the kept verdict
  // The box moves away: free.
  spheres->setObjectPose("box", Pose(Eigen::Translation3d(5.0, 5.0, 5.0)));
  EXPECT_EQ(spheres->firstCollidingState(state, right, columns), -1);
  // Back, then the left arm turns away from it in the state given (no setRobotState).
  spheres->setObjectPose("box",
                         Pose(Eigen::Translation3d(state.linkPose(left_gripper).translation())));
  EXPECT_EQ(spheres->firstCollidingState(state, right, columns), 0);
  const int shoulder_pan = left.front();
  state.setPosition(shoulder_pan, state.position(shoulder_pan) + 0.6);  // outwards
  EXPECT_EQ(spheres->firstCollidingState(state, right, columns), -1);
  spheres->setRobotState(state);  // and that state alone is free
  EXPECT_FALSE(spheres->inCollision());
}

}  // namespace
}  // namespace refinery
