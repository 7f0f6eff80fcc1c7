// IK round trips on pr2_lite's arms: FK of a random valid configuration, IK from another
// configuration, FK of the solution must match the target; limits are respected.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/test_support.h"
#include "refinery/error.h"
#include "refinery/inverse_kinematics.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"

namespace refinery {
namespace {

std::shared_ptr<const RobotModel> pr2Lite() {
  return RobotModel::load(test::sourceDir() / "examples" / "models" / "pr2_lite" / "pr2_lite.urdf");
}

Eigen::VectorXd randomGroupConfig(const RobotModel& model, const JointGroup& group,
                                  Eigen::VectorXd q, Rng& rng) {
  for (int v : group.variables) {
    const auto& l = model.variableLimits()[static_cast<std::size_t>(v)];
    q[v] = rng.uniform(l.lower, l.upper);
  }
  return q;
}

void expectWithinLimits(const RobotModel& model, const Eigen::VectorXd& q) {
  for (int v = 0; v < model.variableCount(); ++v) {
    const auto& l = model.variableLimits()[static_cast<std::size_t>(v)];
    if (!l.bounded) continue;
    EXPECT_GE(q[v], l.lower - 1e-12) << model.variableNames()[static_cast<std::size_t>(v)];
    EXPECT_LE(q[v], l.upper + 1e-12) << model.variableNames()[static_cast<std::size_t>(v)];
  }
}

class IkRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(IkRoundTrip, RandomReachablePoses) {
  const auto model = pr2Lite();
  const JointGroup& group = model->group(GetParam());
  const IkSolver solver(model, GetParam());
  Rng rng(42);
  const int trials = 60;
  int solved = 0;
  for (int t = 0; t < trials; ++t) {
    // The base and torso move too: the target is in the world frame.
    Eigen::VectorXd q = model->defaultPositions();
    q[model->variableIndex("x")] = rng.uniform(-2, 2);
    q[model->variableIndex("theta")] = rng.uniform(-3, 3);
    q[model->variableIndex("torso_lift_joint")] = rng.uniform(0, 0.33);
    const Eigen::VectorXd truth = randomGroupConfig(*model, group, q, rng);
    std::vector<Pose> poses;
    model->forwardKinematics(truth, poses);
    const Pose target = poses[static_cast<std::size_t>(model->linkIndex(group.tip_link))];
    const IkResult result = solver.solve(target, q, rng);
    if (!result.solved()) continue;
    ++solved;
    model->forwardKinematics(result.positions, poses);
    const Pose reached = poses[static_cast<std::size_t>(model->linkIndex(group.tip_link))];
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-4);
    EXPECT_LT(Eigen::AngleAxisd(reached.linear() * target.linear().transpose()).angle(), 1e-3);
    expectWithinLimits(*model, result.positions);
    // Only the group's variables change.
    for (int v = 0; v < model->variableCount(); ++v)
      if (std::find(group.variables.begin(), group.variables.end(), v) == group.variables.end()) {
        EXPECT_EQ(result.positions[v], q[v]);
      }
  }
  EXPECT_GE(solved, trials - 1) << solved << " of " << trials << " solved";
}

INSTANTIATE_TEST_SUITE_P(Pr2LiteArms, IkRoundTrip, ::testing::Values("left_arm", "right_arm"));

TEST(Ik, TipOffsetPositionOnlyAndUnreachable) {
  const auto model = pr2Lite();
  IkOptions options;
  options.tip_link = "l_gripper_palm_link";
  options.tip_offset.translation() = Eigen::Vector3d(0.18, 0, 0);  // = l_gripper_tool_frame
  const IkSolver solver(model, "left_arm", options);
  Rng rng(5);
  const Eigen::VectorXd q0 = model->defaultPositions();
  const Eigen::VectorXd truth = randomGroupConfig(*model, model->group("left_arm"), q0, rng);
  std::vector<Pose> poses;
  model->forwardKinematics(truth, poses);
  const Pose target = poses[static_cast<std::size_t>(model->linkIndex("l_gripper_tool_frame"))];
  const IkResult r = solver.solve(target, q0, rng);
  ASSERT_TRUE(r.solved()) << toString(r.status);
  model->forwardKinematics(r.positions, poses);
  EXPECT_LT(
      (poses[static_cast<std::size_t>(model->linkIndex("l_gripper_tool_frame"))].translation() -
       target.translation())
          .norm(),
      1e-4);
  EXPECT_TRUE(
      solver.tipPose(r.positions)
          .isApprox(poses[static_cast<std::size_t>(model->linkIndex("l_gripper_tool_frame"))],
                    1e-9));

  // Position only: a point in front of the robot, any orientation.
  IkOptions loose;
  loose.orientation = false;
  const IkSolver positioner(model, "right_arm", loose);
  Pose point = Pose::Identity();
  point.translation() = Eigen::Vector3d(0.6, -0.2, 0.8);
  const IkResult p = positioner.solve(point, q0, rng);
  ASSERT_TRUE(p.solved());
  EXPECT_LT((positioner.tipPose(p.positions).translation() - point.translation()).norm(), 1e-4);

  // Out of reach: 3 m away. Not solved, the best found is returned, within limits.
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0, 1);
  IkOptions quick;
  quick.max_attempts = 3;
  const IkResult f = IkSolver(model, "left_arm", quick).solve(far, q0, rng);
  EXPECT_EQ(f.status, IkStatus::NotSolved);
  EXPECT_EQ(f.attempts, 3);
  EXPECT_GT(f.position_error, 1.0);
  expectWithinLimits(*model, f.positions);

  // An expired deadline stops at once.
  const IkResult d = solver.solve(far, q0, rng, Deadline::in(1e-9));
  EXPECT_EQ(d.status, IkStatus::Timeout);
}

TEST(Ik, TorsoAndArmTogether) {
  const auto model = pr2Lite();
  // A chain group written in code is not possible (the model is immutable), so the
  // "whole_body" group is used with a tip: base prismatic x/y, continuous theta, torso, arms.
  IkOptions options;
  options.tip_link = "r_gripper_tool_frame";
  const IkSolver solver(model, "whole_body", options);
  Rng rng(9);
  const Eigen::VectorXd q0 = model->defaultPositions();
  Eigen::VectorXd truth = randomGroupConfig(*model, model->group("whole_body"), q0, rng);
  std::vector<Pose> poses;
  model->forwardKinematics(truth, poses);
  const Pose target = poses[static_cast<std::size_t>(model->linkIndex("r_gripper_tool_frame"))];
  const IkResult r = solver.solve(target, q0, rng);
  ASSERT_TRUE(r.solved());
  expectWithinLimits(*model, r.positions);
}

TEST(Ik, BadGroupOrTip) {
  const auto model = pr2Lite();
  EXPECT_THROW(IkSolver(model, "tentacle"), ModelError);
  IkOptions options;
  options.tip_link = "no_such_link";
  EXPECT_THROW(IkSolver(model, "left_arm", options), ModelError);
  EXPECT_THROW(IkSolver(model, "base"), ModelError);  // not a chain, no tip given
  options.tip_link = "r_gripper_tool_frame";          // the left arm does not move it
  EXPECT_THROW(IkSolver(model, "left_arm", options), ModelError);
}

TEST(Ik, SharedPr2Arm) {
  REFINERY_REQUIRE_SHARED_DATA();
  const auto model = RobotModel::load(test::sharedDataDir() / "robots" / "pr2" / "pr2.urdf");
  IkOptions options;
  options.tip_link = "l_gripper_tool_frame";
  const IkSolver solver(model, "left_arm", options);
  Rng rng(11);
  int solved = 0;
  for (int t = 0; t < 20; ++t) {
    const Eigen::VectorXd q0 = model->defaultPositions();
    const Eigen::VectorXd truth = randomGroupConfig(*model, model->group("left_arm"), q0, rng);
    const IkResult r = solver.solve(solver.tipPose(truth), q0, rng);
    solved += r.solved() ? 1 : 0;
  }
  EXPECT_GE(solved, 19);
}

}  // namespace
}  // namespace refinery
