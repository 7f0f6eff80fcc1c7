// The collision plugins, loaded as a run loads them, pass the SDK's conformance suite; FCL
// also with meshes as triangle surfaces. "spheres" covers the robot with spheres of at most
// 1 cm here: its distances to robot links are short of the exact ones by up to about
// 0.42 x 1 cm = 4.2 mm, within the 5 mm tolerance it is given.
#include "plugin_worlds.h"
#include "refinery/sdk/conformance/collision_world.h"

namespace {

refinery::testing::CollisionWorldFactoryParam pluginParam(const std::string& plugin,
                                                          const std::string& yaml = "{}",
                                                          const std::string& label = "",
                                                          double distance_tolerance = 2e-3) {
  return {label.empty() ? plugin : label,
          [plugin, yaml](std::shared_ptr<const refinery::RobotModel> robot) {
            return refinery::test::makePluginWorld(plugin, std::move(robot), yaml);
          },
          distance_tolerance};
}

}  // namespace

using refinery::testing::CollisionWorldConformance;

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionWorldConformance,
                         ::testing::Values(pluginParam("bullet"), pluginParam("fcl"),
                                           pluginParam("fcl", "{mesh_as: mesh}", "fcl_bvh"),
                                           pluginParam("spheres", "{max_radius: 0.01}", "", 5e-3)),
                         refinery::testing::CollisionWorldFactoryParam::name);
