// RobotModel and RobotState on small URDFs whose link poses are computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "refinery/error.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "temp_files.h"

namespace refinery {
namespace {

using test::TempDir;

// A 2-link planar arm (j1, j2 about z, links 1 m and 0.5 m, base 0.5 m up) with a fixed tip,
// a continuous joint about x on the second link, a prismatic slider turned 90 degrees about z,
// and a prismatic joint mimicking the slider (x2, +0.1).
const char* kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"/>
  <link name="l1"><collision><geometry><box size="0.2 0.1 0.1"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="tip"/>
  <link name="wheel"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="slider"/>
  <link name="follower"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="l2"/><child link="tip"/><origin xyz="0.5 0 0"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="l2"/><child link="wheel"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="slider"/><origin xyz="0 1 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/><limit lower="0.1" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="follow" type="prismatic">
    <parent link="slider"/><child link="follower"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" effort="1" velocity="1"/>
    <mimic joint="slide" multiplier="2" offset="0.1"/>
  </joint>
</robot>
)";

const char* kTinySrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <virtual_joint name="world_joint" type="planar" parent_frame="odom" child_link="base"/>
  <group name="arm"><chain base_link="base" tip_link="tip"/></group>
  <group name="sliders"><joint name="slide"/><joint name="follow"/></group>
  <group name="wheel_group"><link name="wheel"/></group>
  <group name="base"><joint name="world_joint"/></group>
  <group name="everything"><group name="arm"/><group name="base"/><group name="wheel_group"/></group>
  <group_state name="default" group="arm"><joint name="j1" value="0.25"/><joint name="j2" value="-0.5"/></group_state>
  <group_state name="parked" group="base"><joint name="world_joint" value="1 2 0.5"/></group_state>
  <end_effector name="hand" parent_link="tip" group="wheel_group" parent_group="arm"/>
  <disable_collisions link1="l1" link2="wheel" reason="Never"/>
  <disable_collisions link1="wheel" link2="l1" reason="Never"/>
</robot>
)";

Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

class TinyRobot : public ::testing::Test {
 protected:
  void SetUp() override {
    urdf_ = dir_.write("tiny.urdf", kTinyUrdf);
    model_ = RobotModel::load(urdf_);
  }
  Eigen::VectorXd q(double a, double b, double c, double s) const {
    Eigen::VectorXd out = model_->defaultPositions();
    out[model_->variableIndex("j1")] = a;
    out[model_->variableIndex("j2")] = b;
    out[model_->variableIndex("spin")] = c;
    out[model_->variableIndex("slide")] = s;
    return out;
  }
  const Pose& pose(const std::vector<Pose>& poses, const char* link) const {
    return poses[static_cast<std::size_t>(model_->linkIndex(link))];
  }
  TempDir dir_;
  std::filesystem::path urdf_;
  std::shared_ptr<const RobotModel> model_;
};

TEST_F(TinyRobot, StructureVariablesAndLimits) {
  EXPECT_EQ(model_->name(), "tiny");
  EXPECT_EQ(model_->links().size(), 7u);
  EXPECT_EQ(model_->joints().size(), 6u);
  EXPECT_EQ(model_->variableCount(), 4);  // fixed and mimic joints have none
  EXPECT_EQ(model_->links()[static_cast<std::size_t>(model_->rootLink())].name, "base");
  const auto& follow = model_->joints()[static_cast<std::size_t>(model_->jointIndex("follow"))];
  ASSERT_TRUE(follow.mimic.has_value());
  EXPECT_EQ(follow.mimic->joint, model_->jointIndex("slide"));
  EXPECT_EQ(follow.first_variable, -1);
  const auto& limits = model_->variableLimits();
  EXPECT_DOUBLE_EQ(limits[static_cast<std::size_t>(model_->variableIndex("j2"))].lower, -2.5);
  EXPECT_DOUBLE_EQ(limits[static_cast<std::size_t>(model_->variableIndex("slide"))].upper, 0.5);
  EXPECT_FALSE(limits[static_cast<std::size_t>(model_->variableIndex("spin"))].bounded);
  // Zero clamped into the limits.
  EXPECT_DOUBLE_EQ(model_->defaultPositions()[model_->variableIndex("slide")], 0.1);
  EXPECT_EQ(model_->linkIndex("nope"), -1);
  const auto& l2 = model_->links()[static_cast<std::size_t>(model_->linkIndex("l2"))];
  ASSERT_EQ(l2.collision.size(), 1u);
  EXPECT_EQ(l2.collision[0].shape.type, Shape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(l2.collision[0].origin.translation().x(), 0.25);
}

TEST_F(TinyRobot, ForwardKinematicsMatchesHandComputedPoses) {
  for (const auto& [a, b, c, s] : std::vector<std::array<double, 4>>{
           {0.0, 0.0, 0.0, 0.1}, {0.3, -0.7, 1.1, 0.25}, {-2.0, 2.2, -3.0, 0.5}}) {
    std::vector<Pose> poses;
    model_->forwardKinematics(q(a, b, c, s), poses);
    ASSERT_EQ(poses.size(), model_->links().size());
    const Eigen::Vector3d tip(std::cos(a) + 0.5 * std::cos(a + b),
                              std::sin(a) + 0.5 * std::sin(a + b), 0.5);
    EXPECT_TRUE(pose(poses, "tip").translation().isApprox(tip, 1e-12))
        << pose(poses, "tip").translation().transpose();
    EXPECT_TRUE(pose(poses, "tip").linear().isApprox(rotZ(a + b), 1e-12));
    const Eigen::Vector3d wheel(std::cos(a), std::sin(a), 0.7);
    EXPECT_TRUE(pose(poses, "wheel").translation().isApprox(wheel, 1e-12));
    EXPECT_TRUE(pose(poses, "wheel").linear().isApprox(rotZ(a + b) * rotX(c), 1e-12));
    // The slider's x axis points along world y; the mimic moves 2 s + 0.1 up.
    EXPECT_TRUE(pose(poses, "slider").translation().isApprox(Eigen::Vector3d(0, 1 + s, 0), 1e-12));
    EXPECT_TRUE(pose(poses, "follower")
                    .translation()
                    .isApprox(Eigen::Vector3d(0, 1 + s, 2 * s + 0.1), 1e-12));
  }
}

TEST_F(TinyRobot, StateCachesPosesAndRecomputesAfterChange) {
  RobotState state(model_);
  const Pose before = state.linkPose(model_->linkIndex("tip"));
  EXPECT_TRUE(before.translation().isApprox(Eigen::Vector3d(1.5, 0, 0.5), 1e-12));
  state.setPosition("j1", M_PI / 2);
  EXPECT_TRUE(state.linkPose(model_->linkIndex("tip"))
                  .translation()
                  .isApprox(Eigen::Vector3d(0, 1.5, 0.5), 1e-12));
  EXPECT_THROW(state.setPosition("no_such_variable", 1.0), ModelError);
  EXPECT_THROW(state.setPositions(Eigen::VectorXd::Zero(2)), ModelError);
}

// Central differences of the link point's position (rows 0-2) and of the orientation
// (rows 3-5, from R(q+h) R(q-h)^T) against the geometric Jacobian.
void expectJacobianMatchesFiniteDifferences(const RobotModel& model, const Eigen::VectorXd& q,
                                            int link, const Eigen::Vector3d& point) {
  const Eigen::MatrixXd jac = model.jacobian(q, link, point);
  ASSERT_EQ(jac.rows(), 6);
  ASSERT_EQ(jac.cols(), model.variableCount());
  const double h = 1e-6;
  std::vector<Pose> plus;
  std::vector<Pose> minus;
  for (int v = 0; v < model.variableCount(); ++v) {
    Eigen::VectorXd qp = q;
    Eigen::VectorXd qm = q;
    qp[v] += h;
    qm[v] -= h;
    model.forwardKinematics(qp, plus);
    model.forwardKinematics(qm, minus);
    const auto l = static_cast<std::size_t>(link);
    const Eigen::Vector3d dp = (plus[l] * point - minus[l] * point) / (2 * h);
    const Eigen::AngleAxisd dr(plus[l].linear() * minus[l].linear().transpose());
    const Eigen::Vector3d dw = dr.axis() * dr.angle() / (2 * h);
    EXPECT_LT((jac.block<3, 1>(0, v) - dp).norm(), 1e-6)
        << "variable " << model.variableNames()[static_cast<std::size_t>(v)] << ": "
        << jac.block<3, 1>(0, v).transpose() << " vs " << dp.transpose();
    EXPECT_LT((jac.block<3, 1>(3, v) - dw).norm(), 1e-6)
        << "variable " << model.variableNames()[static_cast<std::size_t>(v)];
  }
}

TEST_F(TinyRobot, JacobianMatchesFiniteDifferences) {
  Rng rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd config =
        q(rng.uniform(-3, 3), rng.uniform(-2.5, 2.5), rng.uniform(-3, 3), rng.uniform(0.1, 0.5));
    for (const char* link : {"tip", "wheel", "follower"})
      expectJacobianMatchesFiniteDifferences(*model_, config, model_->linkIndex(link),
                                             Eigen::Vector3d(0.1, -0.2, 0.3));
  }
  // Hand check: at zero, the tip moves along +y for j1 at 1.5 m/rad.
  const Eigen::MatrixXd jac = model_->jacobian(q(0, 0, 0, 0.1), model_->linkIndex("tip"));
  const Eigen::VectorXd j1_column = (Eigen::VectorXd(6) << 0, 1.5, 0, 0, 0, 1).finished();
  EXPECT_TRUE(jac.col(model_->variableIndex("j1")).isApprox(j1_column));
  // The mimic doubles the slider's column.
  const Eigen::MatrixXd jf = model_->jacobian(q(0, 0, 0, 0.1), model_->linkIndex("follower"));
  const Eigen::VectorXd slide_column = (Eigen::VectorXd(6) << 0, 1, 2, 0, 0, 0).finished();
  EXPECT_TRUE(jf.col(model_->variableIndex("slide")).isApprox(slide_column));
}

TEST_F(TinyRobot, AdjacentLinksAreNotChecked) {
  auto idx = [&](const char* n) { return model_->linkIndex(n); };
  EXPECT_FALSE(model_->collisionAllowed(idx("l1"), idx("l2")));    // parent-child
  EXPECT_FALSE(model_->collisionAllowed(idx("l1"), idx("l1")));    // itself
  EXPECT_TRUE(model_->collisionAllowed(idx("l1"), idx("wheel")));  // no SRDF here
  EXPECT_TRUE(model_->linksAdjacent(idx("l2"), idx("wheel")));
  EXPECT_FALSE(model_->linksAdjacent(idx("l1"), idx("wheel")));
  // "tip" has no geometry and hangs off l2 through a fixed joint.
  EXPECT_TRUE(model_->linksAdjacent(idx("l2"), idx("tip")));
  EXPECT_EQ(model_->disabledPairCount(), 0u);
}

TEST(RobotSrdf, GroupsStatesEndEffectorsVirtualJointAndDisabledPairs) {
  TempDir dir;
  const auto urdf = dir.write("tiny.urdf", kTinyUrdf);
  dir.write("tiny.srdf", kTinySrdf);  // found beside the URDF by its stem
  const auto model = RobotModel::load(urdf);
  EXPECT_EQ(model->srdfPath(), dir.path() / "tiny.srdf");
  ASSERT_EQ(model->variableCount(), 7);
  EXPECT_EQ(model->links()[0].name, "odom");
  const auto names = [&](const JointGroup& g) {
    std::vector<std::string> out;
    for (int v : g.variables) out.push_back(model->variableNames()[static_cast<std::size_t>(v)]);
    return out;
  };
  EXPECT_EQ(names(model->group("arm")), (std::vector<std::string>{"j1", "j2"}));
  EXPECT_EQ(model->group("arm").base_link, "base");
  EXPECT_EQ(model->group("arm").tip_link, "tip");
  EXPECT_EQ(names(model->group("sliders")), (std::vector<std::string>{"slide"}));
  EXPECT_EQ(names(model->group("wheel_group")), (std::vector<std::string>{"spin"}));
  EXPECT_EQ(names(model->group("base")),
            (std::vector<std::string>{"world_joint/x", "world_joint/y", "world_joint/theta"}));
  EXPECT_EQ(names(model->group("everything")),
            (std::vector<std::string>{"j1", "j2", "world_joint/x", "world_joint/y",
                                      "world_joint/theta", "spin"}));
  EXPECT_FALSE(model->hasGroup("legs"));
  ASSERT_EQ(model->endEffectors().size(), 1u);
  EXPECT_EQ(model->endEffectors()[0].parent_group, "arm");
  // The "default" group_state sets the default positions.
  EXPECT_DOUBLE_EQ(model->defaultPositions()[model->variableIndex("j1")], 0.25);
  EXPECT_DOUBLE_EQ(model->defaultPositions()[model->variableIndex("j2")], -0.5);
  const auto parked = model->groupState("base", "parked");
  ASSERT_EQ(parked.size(), 3u);
  EXPECT_EQ(parked[2].first, "world_joint/theta");
  EXPECT_DOUBLE_EQ(parked[2].second, 0.5);
  // The same pair twice counts once.
  EXPECT_EQ(model->disabledPairCount(), 1u);
  EXPECT_FALSE(model->collisionAllowed(model->linkIndex("l1"), model->linkIndex("wheel")));

  // The planar base: x, y, theta move the old root.
  RobotState state(model);
  for (const auto& [name, value] : parked) state.setPosition(name, value);
  const Pose& base = state.linkPose(model->linkIndex("base"));
  EXPECT_TRUE(base.translation().isApprox(Eigen::Vector3d(1, 2, 0), 1e-12));
  EXPECT_TRUE(base.linear().isApprox(rotZ(0.5), 1e-12));
  const Eigen::Vector3d tip =
      Eigen::Vector3d(1, 2, 0) + rotZ(0.5) * Eigen::Vector3d(std::cos(0.25) + 0.5 * std::cos(-0.25),
                                                             std::sin(0.25) + 0.5 * std::sin(-0.25),
                                                             0.5);
  EXPECT_TRUE(state.linkPose(model->linkIndex("tip")).translation().isApprox(tip, 1e-12));
  // theta 0.5 plus j1 0.25 plus j2 -0.5.
  EXPECT_TRUE(state.linkPose(model->linkIndex("tip")).linear().isApprox(rotZ(0.25), 1e-12));
  expectJacobianMatchesFiniteDifferences(*model, state.positions(), model->linkIndex("tip"),
                                         Eigen::Vector3d(0.05, 0.02, -0.01));

  // Group positions round trip.
  state.setGroupPositions(model->group("arm"), Eigen::Vector2d(0.1, 0.2));
  EXPECT_TRUE(state.groupPositions(model->group("arm")).isApprox(Eigen::Vector2d(0.1, 0.2)));
}

TEST(RobotSrdf, FloatingVirtualJoint) {
  TempDir dir;
  const auto urdf = dir.write("tiny.urdf", kTinyUrdf);
  dir.write("tiny.srdf", R"(<robot name="tiny">
    <virtual_joint name="free" type="floating" parent_frame="world" child_link="base"/>
    <group name="body"><joint name="free"/></group></robot>)");
  const auto model = RobotModel::load(urdf);
  ASSERT_EQ(model->variableCount(), 11);
  EXPECT_EQ(model->variableNames()[model->joints()[0].first_variable + 6], "free/rot_w");
  EXPECT_DOUBLE_EQ(model->defaultPositions()[model->variableIndex("free/rot_w")], 1.0);
  EXPECT_EQ(model->group("body").variables.size(), 7u);
  Eigen::VectorXd q = model->defaultPositions();
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  q.segment<3>(model->variableIndex("free/trans_x")) = Eigen::Vector3d(0.5, -1, 2);
  q[model->variableIndex("free/rot_x")] = rotation.x();
  q[model->variableIndex("free/rot_y")] = rotation.y();
  q[model->variableIndex("free/rot_z")] = rotation.z();
  q[model->variableIndex("free/rot_w")] = rotation.w();
  q[model->variableIndex("j1")] = 0.4;
  std::vector<Pose> poses;
  model->forwardKinematics(q, poses);
  const Pose& base = poses[static_cast<std::size_t>(model->linkIndex("base"))];
  EXPECT_TRUE(base.translation().isApprox(Eigen::Vector3d(0.5, -1, 2), 1e-12));
  EXPECT_TRUE(base.linear().isApprox(rotation.toRotationMatrix(), 1e-12));
  expectJacobianMatchesFiniteDifferences(*model, q, model->linkIndex("tip"),
                                         Eigen::Vector3d(0.1, 0, 0));
}

TEST(RobotSrdf, ExplicitSrdfOptionWins) {
  TempDir dir;
  const auto urdf = dir.write("tiny.urdf", kTinyUrdf);
  const auto srdf = dir.write("other/any_name.srdf", kTinySrdf);
  RobotLoadOptions options;
  options.srdf = srdf;
  const auto model = RobotModel::load(urdf, options);
  EXPECT_TRUE(model->hasGroup("arm"));
  EXPECT_EQ(model->variableCount(), 7);
  options.use_srdf_disabled_collisions = false;
  const auto open = RobotModel::load(urdf, options);
  EXPECT_TRUE(open->collisionAllowed(open->linkIndex("l1"), open->linkIndex("wheel")));
  EXPECT_EQ(open->disabledPairCount(), 1u);
}

}  // namespace
}  // namespace refinery
