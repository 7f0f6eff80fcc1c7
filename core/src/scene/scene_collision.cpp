// Filling a CollisionWorld from a scene.
#include "refinery/collision_world.h"
#include "refinery/scene.h"

namespace refinery {

void populateCollisionWorld(const SceneState& state, CollisionWorld& world) {
  for (const SceneBody& body : state.scene().bodies()) {
    world.addObject(body.name, body.shapes, state.pose(body.name));
    if (const SceneState::Attachment* a = state.attachment(body.name))
      world.attachObject(body.name, a->link, a->link_T_object);
  }
}

}  // namespace refinery
