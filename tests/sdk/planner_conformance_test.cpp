// The SDK's motion-planner conformance suite on "ompl" with both collision plugins, and the
// task-planner suite on "ff", all loaded from the build's plugin folder.
#include "plugin_factories.h"
#include "refinery/collision_world.h"
#include "refinery/motion_planner.h"
#include "refinery/sdk/conformance/motion_planner.h"
#include "refinery/sdk/conformance/task_planner.h"
#include "refinery/task_planner.h"

namespace {

using refinery::CollisionWorld;
using refinery::MotionPlanner;
using refinery::RobotModel;
using refinery::test::makeBuiltPlugin;

refinery::testing::MotionPlannerFactoryParam ompl(const std::string& world,
                                                  const std::string& planner = "RRTConnect") {
  return {"ompl_" + planner + "_" + world,
          [planner] {
            return makeBuiltPlugin<MotionPlanner>("ompl", "plugins.motion_planner",
                                                  "{planner: " + planner + ", time_limit: 5}");
          },
          [world](std::shared_ptr<const RobotModel> robot) {
            return makeBuiltPlugin<CollisionWorld>(world, "plugins.collision_world", "{}",
                                                   std::move(robot));
          }};
}

}  // namespace

using refinery::testing::MotionPlannerConformance;
using refinery::testing::TaskPlannerConformance;

INSTANTIATE_TEST_SUITE_P(Plugins, MotionPlannerConformance,
                         ::testing::Values(ompl("bullet"), ompl("fcl"), ompl("fcl", "PRM")),
                         refinery::testing::MotionPlannerFactoryParam::name);

INSTANTIATE_TEST_SUITE_P(
    Plugins, TaskPlannerConformance,
    ::testing::Values(refinery::testing::TaskPlannerFactoryParam{
        "ff", [] { return makeBuiltPlugin<refinery::TaskPlanner>("ff", "plugins.task_planner"); }}),
    refinery::testing::TaskPlannerFactoryParam::name);
