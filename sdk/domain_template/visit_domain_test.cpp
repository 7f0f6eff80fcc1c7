// The SDK's domain conformance suite on the built `visit` plugin, loaded the way a run
// loads it, with the planners, collision world and sampler installed with Refinery.
#include <memory>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <refinery/plugin_loader.h>
#include <refinery/robot_model.h>
#include <refinery/sdk/conformance/domain.h>

namespace {

std::shared_ptr<const refinery::RobotModel> robot() {
  static const auto model = refinery::RobotModel::load(std::string(REFINERY_EXAMPLES_DIR) +
                                                       "/models/pr2_lite/pr2_lite.urdf");
  return model;
}

// This build folder first (for librefinery_visit.so), then the installed plugins.
template <class Interface>
std::shared_ptr<Interface> make(const std::string& plugin, const std::string& yaml = "{}") {
  refinery::PluginLoader::Options options;
  options.paths = {VISIT_PLUGIN_DIR};
  options.use_environment = false;
  refinery::PluginLoader loader(options);
  refinery::PluginContext context;
  context.config_file = "visit_domain_test.yaml";
  context.key_path = "plugins." + plugin;
  context.robot = robot();
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = plugin;
  return std::shared_ptr<Interface>(loader.create<Interface>(plugin, config, context));
}

refinery::testing::DomainSetup visitSetup() {
  refinery::testing::DomainSetup setup;
  setup.label = "visit";
  setup.make_domain = [] { return make<refinery::Domain>("visit"); };
  setup.make_world = [] { return make<refinery::CollisionWorld>("bullet"); };
  setup.make_motion_planner = [] {
    return make<refinery::MotionPlanner>("ompl", "{planner: RRTConnect, max_checks: 100000}");
  };
  setup.make_task_planner = [] { return make<refinery::TaskPlanner>("ff"); };
  setup.make_sampler = [](const std::string&) {
    return make<refinery::ParameterSampler>("uniform");
  };
  setup.problem_yaml = "{scene: visit_scene.yaml, spots: [near_spot, far_spot]}";
  setup.config_dir = VISIT_SOURCE_DIR;
  return setup;
}

}  // namespace

using refinery::testing::DomainConformance;
INSTANTIATE_TEST_SUITE_P(Visit, DomainConformance, ::testing::Values(visitSetup()),
                         refinery::testing::DomainSetup::name);
