# refinery::core — value types, the four plugin interfaces, plugin loader, config, robot
# model, scene, PDDL, interface layer, refiners, training. Sources are picked up by folder
# (core/src/<area>/*.cpp) so that each area stays self-contained.
file(GLOB_RECURSE REFINERY_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB_RECURSE REFINERY_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/*.h")

add_library(refinery_core SHARED ${REFINERY_CORE_SOURCES} ${REFINERY_CORE_HEADERS})
add_library(refinery::core ALIAS refinery_core)
set_target_properties(refinery_core PROPERTIES
  OUTPUT_NAME refinery_core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME core)
target_include_directories(refinery_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(refinery_core
  PUBLIC Eigen3::Eigen yaml-cpp Boost::headers Boost::filesystem
  PRIVATE fmt::fmt spdlog::spdlog ${CMAKE_DL_LIBS} Threads::Threads
          urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2 assimp::assimp)
target_compile_definitions(refinery_core PRIVATE
  REFINERY_PLUGIN_SUBDIR="${REFINERY_PLUGIN_SUBDIR}"
  REFINERY_BUILD_PLUGIN_DIR="${REFINERY_PLUGIN_OUTPUT_DIR}"
  REFINERY_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${REFINERY_PLUGIN_SUBDIR}")
refinery_set_warnings(refinery_core)

configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/refinery/version.h" @ONLY)

add_subdirectory(cli)
