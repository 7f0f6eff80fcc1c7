# The collision plugins: the SDK conformance suite on both, their settings, attached
# objects in a scene, and Bullet/FCL agreement on pr2_lite.
set(refinery_collision_plugins bullet_collision fcl_collision)

refinery_add_test(collision_conformance_test SOURCES collision_conformance_test.cpp
  LINK_LIBRARIES refinery::sdk)
add_dependencies(collision_conformance_test ${refinery_collision_plugins})
