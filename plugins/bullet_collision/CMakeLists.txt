# Plugin "bullet": a CollisionWorld on Bullet's btCollisionWorld (double precision).
refinery_add_plugin(bullet_collision
  SOURCES bullet_collision_world.cpp bullet_plugin.cpp
  LINK_LIBRARIES refinery_collision_common refinery::bullet)
