// Registers the "bullet" CollisionWorld plugin. Settings (all optional):
//   padding: 0.0                 metres added around every robot link shape and every
//                                object while it is attached to a link
//   self_padding: 0.0            clearance kept between two robot parts (<= 2 x padding)
//   self_padding_groups: []      only between parts of different ones of these SRDF groups
//                                (e.g. [left_arm, right_arm]); other robot pairs: bare shapes
//   penetration_tolerance: 1e-5  contacts shallower than this do not count
//   mesh_as: convex_hull         meshes collide as their convex hull (the only choice here)
#include "bullet_collision_world.h"
#include "collision_settings.h"
#include "refinery/sdk/register.h"

namespace {

class BulletCollisionWorldFactory : public refinery::CollisionWorldFactory {
 public:
  std::unique_ptr<refinery::CollisionWorld> create(
      const std::string& /*name*/, const YAML::Node& config,
      const refinery::PluginContext& context) const override {
    const auto settings =
        refinery::detail::parseCollisionSettings(config, context, "bullet", {"convex_hull"});
    return std::make_unique<refinery::detail::BulletCollisionWorld>(context.robot, settings);
  }
  std::string description() const override {
    return "Bullet btCollisionWorld (double precision): primitives native, meshes as convex hulls";
  }
};

}  // namespace

REFINERY_REGISTER_COLLISION_WORLD(BulletCollisionWorldFactory, "bullet")
