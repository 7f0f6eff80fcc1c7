# Plugin "bullet": a CollisionWorld on Bullet's collision algorithms (double precision).
refinery_add_plugin(bullet_collision
  SOURCES bullet_collision_world.cpp moved_body_broadphase.cpp pair_algorithms.cpp bullet_plugin.cpp
  LINK_LIBRARIES refinery_collision_common refinery::bullet)
