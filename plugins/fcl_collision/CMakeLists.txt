# Plugin "fcl": a CollisionWorld on FCL 0.7 (DynamicAABBTreeCollisionManager broadphase).
refinery_add_plugin(fcl_collision
  SOURCES fcl_collision_world.cpp fcl_plugin.cpp
  LINK_LIBRARIES refinery_collision_common fcl)
