// The limits trajectories are timed under: URDF velocities (RobotModel), the run config's
// `timing:` section and its errors, and robotTimingLimits that joins them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/run_config.h"
#include "refinery/trajectory_timing.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

class TimingConfigTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratchDir("timing_config", testName()); }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string testName() {
    return ::testing::UnitTest::GetInstance()->current_test_info()->name();
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }
  /// A run config on pr2_lite with `timing` as its `timing:` section.
  fs::path config(const std::string& timing) const {
    const fs::path urdf = test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf";
    return write("run.yaml", "robot: " + urdf.string() + "\ntiming: " + timing + "\n");
  }
  std::string errorOf(const std::string& timing) const {
    try {
      const RunConfig c = RunConfig::load(config(timing));
      robotTimingLimits(*RobotModel::load(c.robot, noMeshes()), c.timing);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static RobotLoadOptions noMeshes() {
    RobotLoadOptions options;
    options.load_meshes = false;
    return options;
  }
  fs::path dir_;
};

TEST_F(TimingConfigTest, TheUrdfVelocityLimitsAreRead) {
  const fs::path urdf = write("r.urdf", R"(<robot name="r">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="arm" type="revolute"><parent link="base"/><child link="a"/>
    <limit lower="-1" upper="1" effort="1" velocity="2.5"/></joint>
  <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="1" effort="1" velocity="0"/></joint>
  <joint name="wheel" type="continuous"><parent link="b"/><child link="c"/>
    <limit effort="1" velocity="4"/></joint>
  <joint name="plane" type="planar"><parent link="c"/><child link="d"/></joint>
</robot>)");
  const auto robot = RobotModel::load(urdf, noMeshes());
  auto velocity = [&](const std::string& name) {
    return robot->variableLimits()[static_cast<std::size_t>(robot->variableIndex(name))]
        .max_velocity;
  };
  EXPECT_EQ(velocity("arm"), 2.5);
  EXPECT_TRUE(std::isinf(velocity("slide"))) << "velocity 0 means none";
  EXPECT_EQ(velocity("wheel"), 4.0);
  EXPECT_TRUE(std::isinf(velocity("plane/x")));
  EXPECT_TRUE(std::isinf(velocity("plane/theta")));

  // Where the URDF gives none the config's defaults fill in, by kind of variable.
  const TimingSettings defaults;
  const MotionLimits limits = robotTimingLimits(*robot, defaults);
  auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(robot->variableIndex(name));
  };
  EXPECT_EQ(limits.max_velocity[at("arm")], 2.5);
  EXPECT_EQ(limits.max_velocity[at("slide")], defaults.velocity_linear);
  EXPECT_EQ(limits.max_velocity[at("plane/y")], defaults.velocity_linear);
  EXPECT_EQ(limits.max_velocity[at("plane/theta")], defaults.velocity_angular);
  EXPECT_EQ(limits.max_acceleration[at("arm")], defaults.acceleration_angular);
  EXPECT_EQ(limits.max_acceleration[at("slide")], defaults.acceleration_linear);
  // The waypoints of Refinery's trajectories are unwrapped and validated segment by
  // segment as plain interpolation: that is what is timed, continuous joints included.
  EXPECT_EQ(limits.wraps, std::vector<bool>(6, false));
  Trajectory t;
  t.joint_names = {"wheel"};
  t.waypoints = {Eigen::VectorXd::Constant(1, 3.0), Eigen::VectorXd::Constant(1, -3.0)};
  timeTrajectory(t, *robot, limits);
  ASSERT_EQ(t.times.size(), 2u);
  EXPECT_DOUBLE_EQ(t.times[1], restToRestTime(6.0, 4.0, defaults.acceleration_angular));
  t.joint_names = {"no_such_joint"};
  EXPECT_THROW(timeTrajectory(t, *robot, limits), Error);
}

TEST_F(TimingConfigTest, TheSectionIsOptionalAndEveryFormIsRead) {
  const fs::path urdf = test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf";
  const RunConfig plain = RunConfig::load(write("plain.yaml", "robot: " + urdf.string() + "\n"));
  EXPECT_EQ(plain.timing.acceleration_angular, TimingSettings().acceleration_angular);
  EXPECT_TRUE(plain.timing.joints.empty());

  const RunConfig one = RunConfig::load(config("{velocity: 0.3, acceleration: 2}"));
  EXPECT_EQ(one.timing.velocity_linear, 0.3);
  EXPECT_EQ(one.timing.velocity_angular, 0.3);
  EXPECT_EQ(one.timing.acceleration_linear, 2.0);
  EXPECT_EQ(one.timing.acceleration_angular, 2.0);

  const RunConfig c =
      RunConfig::load(config("{acceleration: {linear: 0.5, angular: 3}, joints: {torso_lift_joint: "
                             "{velocity: 0.01, acceleration: 0.1}, theta: {acceleration: 0.7}}}"));
  EXPECT_EQ(c.timing.acceleration_linear, 0.5);
  EXPECT_EQ(c.timing.acceleration_angular, 3.0);
  const auto robot = RobotModel::load(c.robot, noMeshes());
  const MotionLimits limits = robotTimingLimits(*robot, c.timing);
  auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(robot->variableIndex(name));
  };
  EXPECT_EQ(limits.max_velocity[at("torso_lift_joint")], 0.01);
  EXPECT_EQ(limits.max_acceleration[at("torso_lift_joint")], 0.1);
  EXPECT_EQ(limits.max_acceleration[at("theta")], 0.7);
  EXPECT_EQ(limits.max_acceleration[at("x")], 0.5);
  EXPECT_EQ(limits.max_acceleration[at("l_elbow_flex_joint")], 3.0);
  EXPECT_EQ(limits.max_velocity[at("l_elbow_flex_joint")], 3.3);  // the URDF's
}

TEST_F(TimingConfigTest, BadValuesAreErrorsNamingFileLineAndKey) {
  auto expectError = [&](const std::string& timing, const std::string& part) {
    const std::string message = errorOf(timing);
    EXPECT_NE(message.find(part), std::string::npos) << timing << " -> " << message;
    EXPECT_NE(message.find("run.yaml:2:"), std::string::npos) << timing << " -> " << message;
  };
  expectError("{acceleration: -1}", "timing.acceleration: must be a finite number > 0");
  expectError("{acceleration: 0}", "timing.acceleration: must be a finite number > 0");
  expectError("{velocity: {linear: 0.5, angualr: 1}}", "unknown key 'angualr'");
  expectError("{velocity: fast}", "timing.velocity: expected a number");
  expectError("{accel: 1}", "unknown key 'accel'");
  expectError("[1, 2]", "timing");
  expectError("{joints: {theta: {velocity: 0}}}", "timing.joints.theta.velocity: must be");
  expectError("{joints: {theta: {acceleration: -2}}}", "timing.joints.theta.acceleration");
  expectError("{joints: {theta: {speed: 1}}}", "unknown key 'speed'");
  expectError("{joints: {thetta: {velocity: 1}}}",
              "timing.joints.thetta: robot 'pr2_lite' has no joint or variable 'thetta'");
  expectError("{joints: {head_joint: {velocity: 1}}}", "does not move on its own");
  expectError("{joints: {l_elbow_flex_joint: {velocity: 4}}}",
              "timing.joints.l_elbow_flex_joint.velocity: 4 exceeds the URDF's limit 3.3");
  EXPECT_EQ(errorOf("{joints: {l_elbow_flex_joint: {velocity: 3}}}"), "");
}

}  // namespace
}  // namespace refinery
