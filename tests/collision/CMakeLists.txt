# The collision plugins: the SDK conformance suite on both, their settings, attached
# objects in a scene, and Bullet/FCL agreement on pr2_lite (and the real PR2).
set(refinery_collision_plugins bullet_collision fcl_collision sphere_collision)
foreach(t IN ITEMS collision_conformance_test collision_agreement_test attached_object_test
                   collision_settings_test collision_threads_test pair_cache_test)
  string(REPLACE "_test" "" stem "${t}")
  refinery_add_test(${t} SOURCES ${stem}_test.cpp LINK_LIBRARIES refinery::sdk Threads::Threads)
  add_dependencies(${t} ${refinery_collision_plugins})
endforeach()

refinery_add_test(convex_hull_test SOURCES convex_hull_test.cpp
  LINK_LIBRARIES refinery_collision_common refinery::bullet)

# The "spheres" plugin's covers contain their shapes and stay on FCL's safe side.
refinery_add_test(sphere_cover_test SOURCES sphere_cover_test.cpp
  LINK_LIBRARIES sphere_world_objects fcl_world_objects refinery_collision_common fcl)
add_dependencies(sphere_cover_test ${refinery_collision_plugins})
# Its many-states-at-once check: lane kinematics, and batches against one state at a time.
refinery_add_test(sphere_batch_test SOURCES sphere_batch_test.cpp
  LINK_LIBRARIES sphere_world_objects fcl_world_objects refinery_collision_common fcl)
add_dependencies(sphere_batch_test ${refinery_collision_plugins})
