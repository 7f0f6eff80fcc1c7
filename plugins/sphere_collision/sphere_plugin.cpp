// Registers the "spheres" CollisionWorld plugin (sphere_collision_world.h). Settings (all
// optional): those of "bullet" and "fcl" (padding, self_padding, penetration_tolerance;
// mesh_as: convex_hull, hull_max_vertices for the free objects FCL checks; not
// self_padding_groups), and
//   max_radius: 0.02   metres, the largest sphere of a cover's grid (smaller: tighter and
//                      more spheres); a link that is spheres already keeps them
#include "collision_settings.h"
#include "refinery/sdk/register.h"
#include "sphere_collision_world.h"

namespace {

class SphereCollisionWorldFactory : public refinery::CollisionWorldFactory {
 public:
  std::unique_ptr<refinery::CollisionWorld> create(
      const std::string& /*name*/, const YAML::Node& config,
      const refinery::PluginContext& context) const override {
    double max_radius = 0.02;
    const auto settings = refinery::detail::parseCollisionSettings(
        config, context, "spheres", {"convex_hull"}, [&](refinery::ConfigReader& reader) {
          max_radius = reader.getPositive("max_radius", max_radius);
          // Its self pairs keep one clearance (a threshold per sphere pair), not one per pair.
          if (reader.has("self_padding_groups"))
            reader.failAt("self_padding_groups",
                          "collision plugin 'spheres' keeps self_padding between every two "
                          "robot parts (bullet and fcl read self_padding_groups)");
        });
    return std::make_unique<refinery::detail::SphereCollisionWorld>(context.robot, settings,
                                                                    max_radius);
  }
  std::string description() const override {
    return "the robot as sphere covers (SIMD, xsimd) against exact primitives; object pairs in FCL";
  }
};

}  // namespace

REFINERY_REGISTER_COLLISION_WORLD(SphereCollisionWorldFactory, "spheres")
