# refinery_app: what only applications need — the bench harness (bench/), the pictures
# (pictures/: run SVGs, density plots), the progress bar and the JSON of a run. Linked
# into the `refinery` executable and the tests of those parts; not part of refinery::core,
# which stays the framework.
file(GLOB_RECURSE REFINERY_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(refinery_app STATIC ${REFINERY_APP_SOURCES})
target_include_directories(refinery_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(refinery_app PUBLIC refinery::core
  PRIVATE fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
refinery_set_warnings(refinery_app)

# The build's commit (refinery_build_id.h), for `refinery bench`'s shard manifests.
set(REFINERY_BUILD_ID_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/refinery_build_id.h")
add_custom_target(refinery_build_id
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${REFINERY_BUILD_ID_HEADER}
          -P "${PROJECT_SOURCE_DIR}/cmake/build_id.cmake"
  BYPRODUCTS "${REFINERY_BUILD_ID_HEADER}"
  COMMENT "" VERBATIM)
add_dependencies(refinery_app refinery_build_id)
target_include_directories(refinery_app PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
