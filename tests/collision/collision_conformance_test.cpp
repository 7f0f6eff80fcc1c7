// Both collision plugins, loaded as a run loads them, pass the SDK's conformance suite;
// FCL also with meshes as triangle surfaces.
#include "plugin_worlds.h"
#include "refinery/sdk/conformance/collision_world.h"

namespace {

refinery::testing::CollisionWorldFactoryParam pluginParam(const std::string& plugin,
                                                          const std::string& yaml = "{}",
                                                          const std::string& label = "") {
  return {label.empty() ? plugin : label,
          [plugin, yaml](std::shared_ptr<const refinery::RobotModel> robot) {
            return refinery::test::makePluginWorld(plugin, std::move(robot), yaml);
          }};
}

}  // namespace

using refinery::testing::CollisionWorldConformance;

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionWorldConformance,
                         ::testing::Values(pluginParam("bullet"), pluginParam("fcl"),
                                           pluginParam("fcl", "{mesh_as: mesh}", "fcl_bvh")),
                         refinery::testing::CollisionWorldFactoryParam::name);
