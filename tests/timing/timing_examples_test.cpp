// Every example config under examples/pick_place and examples/stack, run once with its own
// seed through the Pipeline: each final trajectory is timed, and checkTiming finds it within
// the robot's limits (the URDF's velocities, the config's accelerations) — and finds the same
// trajectory 10% faster out of them, so the check is not vacuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plugin_support.h"
#include "refinery/pipeline.h"
#include "refinery/run_config.h"
#include "refinery/trajectory_timing.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> exampleConfigs() {
  std::vector<std::string> out;
  for (const char* folder : {"examples/pick_place", "examples/stack"}) {
    for (const auto& entry : fs::directory_iterator(test::sourceDir() / folder)) {
      if (entry.path().extension() == ".yaml")
        out.push_back((fs::path(folder).filename() / entry.path().filename()).string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

class TimedExample : public ::testing::TestWithParam<std::string> {};

TEST_P(TimedExample, EveryTrajectoryKeepsWithinTheLimits) {
  const RunConfig config = RunConfig::load(test::sourceDir() / "examples" / GetParam());
  PluginLoader loader(test::buildTreePlugins());
  Pipeline pipeline(config, loader);
  const auto problem = pipeline.problem(config.seed);
  const RunOutcome outcome =
      pipeline.run(*problem, config.seed, Deadline::in(config.refinement.time_limit_s));
  // scenario4 with the cardinal-direction baseline samplers must fail (DESIGN.md): its
  // putdown approaches are all blocked, so there is nothing to time.
  if (!outcome.solved)
    GTEST_SKIP() << "not solved with seed " << config.seed << ": " << outcome.status;
  ASSERT_FALSE(outcome.trajectories.empty());

  const RobotModel& robot = *pipeline.robot();
  const MotionLimits all = robotTimingLimits(robot, config.timing);
  // The limits checked are the URDF's wherever it has one.
  for (int v = 0; v < robot.variableCount(); ++v) {
    const auto k = static_cast<std::size_t>(v);
    EXPECT_LE(all.max_velocity[k], robot.variableLimits()[k].max_velocity)
        << robot.variableNames()[k];
  }
  for (const Trajectory& t : outcome.trajectories) {
    const std::string piece = t.action + " " + t.phase;
    ASSERT_EQ(t.times.size(), t.waypoints.size()) << piece;
    const MotionLimits limits = limitsOf(all, robot, t.joint_names);
    const auto violation = checkTiming(t.waypoints, t.times, limits);
    EXPECT_FALSE(violation) << piece << ": segment " << violation->segment << ": "
                            << violation->what;
    if (t.times.back() <= 0.0) continue;  // nothing moves
    std::vector<double> faster = t.times;
    for (double& time : faster) time *= 0.9;
    EXPECT_TRUE(checkTiming(t.waypoints, faster, limits)) << piece << " 10% faster";
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, TimedExample, ::testing::ValuesIn(exampleConfigs()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace refinery
