// The straight pieces of grasps and putdowns (plugins/manipulation/straight_pieces.h): with
// a Cartesian step the tool frame keeps to its line and continuous joints do not wrap;
// without one a piece is the joint-space line to one IK solution, as before.
#include <gtest/gtest.h>

#include <cmath>

#include "manipulation/straight_pieces.h"
#include "pick_place_fixture.h"

namespace refinery {
namespace {

struct PieceRig {
  test::OperatorRig rig{test::paperTableProblem(0.80, 0.24)};
  ManipulationResources res = rig.resources();
  const ArmInfo& arm = rig.arms().front();
  const JointGroup& group = rig.robot()->group(arm.group);

  Pose toolPose(const RobotState& state) const {
    return state.linkPose(state.model().linkIndex(arm.tip_link));
  }
  RobotState withArm(const Eigen::VectorXd& q) const {
    RobotState state = rig.initial().robot;
    state.setGroupPositions(group, q);
    return state;
  }
};

/// The straight piece from the arm's start to 6 cm forward and 8 cm down (10 cm), with
/// `cartesian_step` `step`: its ends' tool poses `a` and `b`, its last state `to` and its
/// waypoints; false when it has none.
bool forwardAndDown(PieceRig& p, double step, Pose& a, Pose& b, RobotState& to,
                    detail::ArmPath& path) {
  p.res.settings.cartesian_step = step;
  const RobotState& from = p.rig.initial().robot;
  a = p.toolPose(from);
  b = a;
  b.translation() += Eigen::Vector3d(0.06, 0.0, -0.08);
  to = from;
  return detail::solveStraightPiece(p.res, p.arm, from, a, b, to, path);
}

TEST(StraightPieces, TheToolKeepsToItsLineAtEveryWaypoint) {
  PieceRig p;
  const RobotState& from = p.rig.initial().robot;
  Pose a, b;
  RobotState to = from;
  detail::ArmPath path;
  ASSERT_TRUE(forwardAndDown(p, 0.02, a, b, to, path));
  ASSERT_EQ(path.size(), 6u);  // five waypoints of 2 cm after the start
  EXPECT_TRUE(path.front().isApprox(from.groupPositions(p.group)));
  EXPECT_TRUE(path.back().isApprox(to.groupPositions(p.group)));
  const Eigen::Vector3d line = (b.translation() - a.translation()).normalized();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d at = p.toolPose(p.withArm(path[i])).translation() - a.translation();
    EXPECT_LT((at - at.dot(line) * line).norm(), 2e-3) << "waypoint " << i;
    EXPECT_NEAR(at.dot(line), 0.1 * static_cast<double>(i) / 5.0, 2e-3) << "waypoint " << i;
    if (i > 0) {
      EXPECT_LE((path[i] - path[i - 1]).cwiseAbs().maxCoeff(), p.res.settings.cartesian_max_jump);
    }
  }
}

TEST(StraightPieces, WithoutACartesianStepAPieceIsOneIkSolutionAway) {
  PieceRig p;
  Pose a, b;
  RobotState to = p.rig.initial().robot;
  detail::ArmPath path;
  ASSERT_TRUE(forwardAndDown(p, 0.0, a, b, to, path));
  ASSERT_EQ(path.size(), 2u);
  EXPECT_LT((p.toolPose(to).translation() - b.translation()).norm(), 2e-3);
}

// The IK keeps continuous joints in [-pi, pi]: a wrist roll turning across pi would come
// back a whole turn away, and its straight piece would spin the hand around.
TEST(StraightPieces, AContinuousJointTurningAcrossPiDoesNotWrap) {
  PieceRig p;
  p.res.settings.cartesian_step = 0.02;
  const int wrist = p.rig.robot()->variableIndex(p.arm.name == "left" ? "l_wrist_roll_joint"
                                                                      : "r_wrist_roll_joint");
  RobotState from = p.rig.initial().robot;
  from.setPosition(wrist, M_PI - 0.05);
  const Pose a = p.toolPose(from);
  // A turn of the hand about the wrist roll's axis, 0.2 rad: across pi.
  const Eigen::Vector3d axis =
      p.rig.robot()->joints()[static_cast<std::size_t>(p.rig.robot()->variableJoint(wrist))].axis;
  const Pose wrist_link =
      from.linkPose(p.rig.robot()
                        ->joints()[static_cast<std::size_t>(p.rig.robot()->variableJoint(wrist))]
                        .child_link);
  Pose b = a;
  b.linear() = Eigen::AngleAxisd(0.2, wrist_link.linear() * axis).toRotationMatrix() * a.linear();
  RobotState to = from;
  detail::ArmPath path;
  ASSERT_TRUE(detail::solveStraightPiece(p.res, p.arm, from, a, b, to, path));
  EXPECT_NEAR(to.position(wrist), M_PI + 0.15, 0.05);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_LE((path[i] - path[i - 1]).cwiseAbs().maxCoeff(), p.res.settings.cartesian_max_jump);
  }
}

TEST(StraightPieces, ARetreatIsThePlaceReversed) {
  const detail::ArmPath path{Eigen::Vector2d(0, 1), Eigen::Vector2d(2, 3), Eigen::Vector2d(4, 5)};
  const detail::ArmPath back = detail::reversed(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_TRUE(back.front().isApprox(path.back()));
  EXPECT_TRUE(back.back().isApprox(path.front()));
}

}  // namespace
}  // namespace refinery
