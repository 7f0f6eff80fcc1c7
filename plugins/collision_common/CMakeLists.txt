# What the Bullet and FCL collision worlds share so that they have the SAME semantics: the
# book-keeping of bodies, attachments and allowed pairs, the YAML settings, and the convex
# hulls of meshes (both backends collide the identical hull). A static library (not a
# plugin) linked into both plugin modules; hidden visibility like them.
add_library(refinery_collision_common STATIC
  body_table.cpp
  body_table_world.cpp
  collision_settings.cpp
  convex_hull.cpp
  convex_hull_cache.cpp
  self_clearance_scope.cpp)
target_include_directories(refinery_collision_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(refinery_collision_common PUBLIC refinery::core PRIVATE refinery::bullet)
set_target_properties(refinery_collision_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON)
refinery_set_warnings(refinery_collision_common)
