// The SDK's domain conformance suite on the in-tree domains, each made through the loader
// as a run makes it, with pr2_lite, bullet, ompl, ff and uniform samplers.
#include <refinery/sdk/conformance/domain.h>

#include "plugin_factories.h"
#include "refinery/robot_model.h"
#include "test_support.h"

namespace refinery {
namespace {

using testing::DomainConformance;

std::shared_ptr<const RobotModel> pr2Lite() {
  static const std::shared_ptr<const RobotModel> robot =
      RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf");
  return robot;
}

testing::DomainSetup setupFor(const std::string& label, const std::string& domain,
                              const std::string& problem_yaml) {
  testing::DomainSetup setup;
  setup.label = label;
  setup.make_domain = [domain] {
    return test::makeBuiltPlugin<Domain>(domain, "domain", "{}", pr2Lite());
  };
  setup.make_world = [] {
    return test::makeBuiltPlugin<CollisionWorld>("bullet", "plugins.collision_world",
                                                 "{padding: 0.004}", pr2Lite());
  };
  setup.make_motion_planner = [] {
    return test::makeBuiltPlugin<MotionPlanner>(
        "ompl", "plugins.motion_planner", "{planner: RRTConnect, max_checks: 100000}", pr2Lite());
  };
  setup.make_task_planner = [] {
    return test::makeBuiltPlugin<TaskPlanner>("ff", "plugins.task_planner");
  };
  setup.make_sampler = [](const std::string&) {
    return test::makeBuiltPlugin<ParameterSampler>("uniform", "plugins.samplers.pose");
  };
  setup.problem_yaml = problem_yaml;
  setup.config_dir = test::sourceDir() / "examples/pick_place";
  return setup;
}

INSTANTIATE_TEST_SUITE_P(
    InTree, DomainConformance,
    ::testing::Values(setupFor("pick_place_scenario1", "pick_place",
                               "{scenario: paper, number: 1}"),
                      setupFor("pick_place_set_table", "pick_place",
                               "{scene: ../scenes/set_table.yaml, goal: [{object: cup, region: "
                               "cup_mat}, {object: jar, region: jar_mat}]}"),
                      setupFor("stack_tower", "stack", "{scenario: tower, blocks: 3}")),
    testing::DomainSetup::name);

}  // namespace
}  // namespace refinery
