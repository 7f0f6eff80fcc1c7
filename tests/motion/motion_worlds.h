#pragma once
// What the motion tests and benchmarks share (no GoogleTest here): the "ompl" planner made
// through the PluginLoader (collision worlds come from collision/plugin_worlds.h), and the
// pr2_lite arm reach over the paper's table with a wall between start and goal.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "collision/plugin_worlds.h"
#include "plugin_support.h"
#include "refinery/collision_world.h"
#include "refinery/motion_planner.h"
#include "refinery/plugin_loader.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace refinery::test {

/// The "ompl" planner with settings `yaml` (a mapping), as a run makes it.
inline PluginPtr<MotionPlanner> makeOmpl(const std::string& yaml = "{}", std::uint64_t seed = 1,
                                         const std::string& config_file = "") {
  PluginLoader loader(test::buildTreePlugins());
  PluginContext context;
  context.config_file = config_file;
  context.key_path = "plugins.motion_planner";
  context.seed = seed;
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = "ompl";
  return loader.create<MotionPlanner>("ompl", config, context);
}

inline std::vector<PlacedShape> boxShape(double x, double y, double z) {
  return {PlacedShape{Shape::box(x, y, z), Pose::Identity()}};
}
inline Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

inline std::filesystem::path pr2LiteUrdfPath() {
  return std::filesystem::path(REFINERY_SOURCE_DIR) / "examples/models/pr2_lite/pr2_lite.urdf";
}

/// pr2_lite 1 m from the paper's table (examples/scenes/paper_table.yaml), torso up 0.3 m,
/// left arm tucked. The right arm reaches from a pre-grasp above the table's right half
/// (gripper pointing down at about (0.78, -0.46, 0.95)) to one beyond the target can (about
/// (0.74, 0.14, 0.94)); a 35 cm high wall on the table at y = -0.2 stands between them.
struct Pr2TableReach {
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const Scene> scene;
  RobotState start;
  Eigen::VectorXd goal;

  static Pr2TableReach make() {
    auto robot = RobotModel::load(pr2LiteUrdfPath());
    auto scene = Scene::load(std::filesystem::path(REFINERY_SOURCE_DIR) /
                             "examples/scenes/paper_table.yaml");
    RobotState start(robot);
    start.setPosition("torso_lift_joint", 0.3);
    for (const auto& [name, value] : robot->groupState("left_arm", "tucked"))
      start.setPosition(name, value);
    Eigen::VectorXd from(7), to(7);
    from << -0.384386, -0.0869679, -1.9815, -0.212847, -1.21335, -1.28676, -0.735465;
    to << 0.539553, -0.234304, -3.41946, -0.548126, -0.205558, -0.921619, 0.0207449;
    start.setGroupPositions(robot->group("right_arm"), from);
    return Pr2TableReach{robot, scene, start, to};
  }

  /// A world of `plugin` (settings `yaml`) holding the scene's bodies and the wall.
  std::shared_ptr<CollisionWorld> world(const std::string& plugin,
                                        const std::string& yaml = "{}") const {
    auto world = makePluginWorld(plugin, robot, yaml);
    world->setRobotState(start);
    populateCollisionWorld(SceneState(scene), *world);
    world->addObject("wall", boxShape(0.3, 0.04, 0.35), at(0.85, -0.2, 0.975));
    return world;
  }
};

}  // namespace refinery::test
