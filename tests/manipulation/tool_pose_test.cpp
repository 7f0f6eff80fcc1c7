// Tool poses for grippers that approach along different axes: the arm's approach axis is
// inferred from its tool frame (pr2_lite: x, the Panda: z), and horizontalToolPose points
// that axis along the heading, with the gripper's fingers closing horizontally.
#include <gtest/gtest.h>

#include <cmath>

#include "manipulation/manipulation_domain.h"
#include "manipulation/world_sync.h"
#include "refinery/arms.h"
#include "refinery/error.h"
#include "test_support.h"

namespace refinery {
namespace {

TEST(ToolPose, ApproachAxisIsInferredFromTheToolFrame) {
  const auto pr2 = RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf");
  for (const ArmInfo& arm : findArms(*pr2)) EXPECT_EQ(arm.approach_axis, Eigen::Vector3d::UnitX());
  RobotLoadOptions options;
  options.load_meshes = false;
  const auto panda =
      RobotModel::load(test::sourceDir() / "examples/models/panda/panda.urdf", options);
  const std::vector<ArmInfo> arms = findArms(*panda);
  ASSERT_EQ(arms.size(), 1u);
  EXPECT_EQ(arms[0].name, "arm");
  EXPECT_EQ(arms[0].tip_link, "panda_grasptarget");
  EXPECT_EQ(arms[0].approach_axis, Eigen::Vector3d::UnitZ());
}

TEST(ToolPose, TheApproachAxisPointsAlongTheHeadingAndTheFingersCloseHorizontally) {
  const Eigen::Vector3d at(1, 2, 3);
  const double yaw = 0.7;
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0);
  for (const Eigen::Vector3d& approach :
       {Eigen::Vector3d::UnitX().eval(), Eigen::Vector3d::UnitZ().eval(),
        Eigen::Vector3d(0, -1, 0)}) {
    const Pose pose = detail::horizontalToolPose(at, yaw, approach);
    EXPECT_TRUE(pose.translation().isApprox(at));
    EXPECT_TRUE((pose.linear() * approach).isApprox(heading, 1e-12)) << approach.transpose();
    EXPECT_NEAR(pose.linear().determinant(), 1.0, 1e-12);
    // The third axis, neither approach nor up, is horizontal: parallel-jaw fingers close
    // across the object, not above and below it.
    const Eigen::Vector3d up = std::abs(approach.x()) > 0.5 ? Eigen::Vector3d::UnitZ().eval()
                                                            : Eigen::Vector3d::UnitX().eval();
    EXPECT_NEAR((pose.linear() * up.cross(approach)).z(), 0.0, 1e-12);
    EXPECT_TRUE((pose.linear() * up).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  }
  // The PR2's gripper (x approach) keeps today's pose: a rotation about z only.
  EXPECT_TRUE(detail::horizontalToolPose(at, yaw, Eigen::Vector3d::UnitX())
                  .linear()
                  .isApprox(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

// The domain's `arms:` setting overrides what findArms inferred; a link that is not the
// robot's, or not below the arm's chain, an axis that is not one, and an arm the robot
// does not have are ConfigErrors naming the key.
std::string domainError(const std::string& arms_yaml, std::vector<ArmInfo>* arms = nullptr) {
  auto robot = RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf");
  PluginContext context;
  context.robot = robot;
  context.config_file = "run.yaml";
  context.key_path = "domain";
  const YAML::Node settings = YAML::Load("{plugin: pick_place, arms: " + arms_yaml + "}");
  try {
    ManipulationDomain domain(
        settings, context,
        BuiltinPddl{"(define (domain d))", "builtin", "(define (domain d))", "builtin"}, {});
    if (arms != nullptr) *arms = domain.arms();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ToolPose, TheDomainsArmsSettingOverridesToolFrameAndApproachAxis) {
  std::vector<ArmInfo> arms;
  ASSERT_EQ(domainError("{left: {tool_frame: l_gripper_palm_link, approach_axis: -y}}", &arms), "");
  ASSERT_EQ(arms.size(), 2u);
  EXPECT_EQ(arms[0].tip_link, "l_gripper_palm_link");
  EXPECT_EQ(arms[0].approach_axis, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(arms[1].tip_link, "r_gripper_tool_frame") << "the right arm keeps what was inferred";
  for (const auto& [yaml, expected] : std::vector<std::pair<std::string, std::string>>{
           {"{left: {tool_frame: no_link}}", "tool frame 'no_link' is not a link"},
           {"{left: {tool_frame: base_link}}", "is not on or below the chain's tip"},
           {"{left: {approach_axis: w}}", "expected one of +x, -x, +y, -y, +z, -z"},
           {"{middle: {approach_axis: x}}", "unknown key 'middle'"}}) {
    const std::string m = domainError(yaml);
    EXPECT_NE(m.find(expected), std::string::npos) << yaml << ": " << m;
    EXPECT_NE(m.find("run.yaml:1:"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace refinery
