# Plugin "fcl": a CollisionWorld on FCL 0.7 (DynamicAABBTreeCollisionManager broadphase).
# The world itself is an object library: the "spheres" plugin keeps its free objects in one.
refinery_add_plugin_objects(fcl_world_objects SOURCES fcl_collision_world.cpp
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" LINK_LIBRARIES refinery_collision_common fcl)
refinery_add_plugin(fcl_collision
  SOURCES fcl_plugin.cpp
  LINK_LIBRARIES fcl_world_objects refinery_collision_common fcl)
