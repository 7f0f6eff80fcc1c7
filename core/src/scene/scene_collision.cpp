// Filling a CollisionWorld from a scene.
#include "refinery/collision_world.h"
#include "refinery/scene.h"

namespace refinery {

void populateCollisionWorld(const SceneState& state, CollisionWorld& world) {
  const auto& bodies = state.scene().bodies();
  for (const SceneBody& body : bodies) {
    world.addObject(body.name, body.shapes, state.pose(body.name));
    if (const SceneState::Attachment* a = state.attachment(body.name))
      world.attachObject(body.name, a->link, a->link_T_object);
  }
  // Bodies that never move (tables, walls, posts) may touch each other as they stand:
  // walls that meet at a corner or a post on a table are the scene, not a collision.
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].kind == BodyKind::Movable) continue;
    for (std::size_t j = i + 1; j < bodies.size(); ++j) {
      if (bodies[j].kind != BodyKind::Movable)
        world.setCollisionAllowed(bodies[i].name, bodies[j].name, true);
    }
  }
}

}  // namespace refinery
