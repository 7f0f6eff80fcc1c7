# Plugin "spheres": the robot as sphere covers checked with SIMD (xsimd, Debian's
# libxsimd-dev) against exact primitives; pairs of free objects in FCL (fcl_world_objects).
# Only the headers: Debian's xsimd CMake target also asks to link xtl, which it does not need.
find_path(REFINERY_XSIMD_INCLUDE_DIR xsimd/xsimd.hpp DOC "Folder holding xsimd/xsimd.hpp")
if(NOT REFINERY_XSIMD_INCLUDE_DIR)
  message(FATAL_ERROR "xsimd not found: install libxsimd-dev (cmake/debian-packages.txt)")
endif()
refinery_add_plugin_objects(sphere_world_objects
  SOURCES sphere_cover.cpp sphere_collision_world.cpp sphere_batch.cpp batch_kinematics.cpp
  INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
  LINK_LIBRARIES fcl_world_objects refinery_collision_common fcl)
target_include_directories(sphere_world_objects SYSTEM PUBLIC "${REFINERY_XSIMD_INCLUDE_DIR}")
refinery_add_plugin(sphere_collision
  SOURCES sphere_plugin.cpp
  LINK_LIBRARIES sphere_world_objects fcl_world_objects refinery_collision_common fcl)
# xsimd's sincos keeps a scalar fallback for huge angles (xsimd_rem_pio2.hpp) that GCC 12,
# inlining it into the lane kinematics at -O2 with the sanitizers, reports as "may be used
# uninitialized" from inside the library's own header.
set_source_files_properties(batch_kinematics.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
