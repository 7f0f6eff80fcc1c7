# refinery::core — value types, the five plugin interfaces, plugin loader, config, robot
# model, scene, PDDL parsing and validation, refiners, the pipeline loop, training. Sources are picked up by folder
# (core/src/<area>/*.cpp) so that each area stays self-contained.
file(GLOB_RECURSE REFINERY_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB_RECURSE REFINERY_CORE_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/*.h")

# The default config (examples/defaults.yaml) is built in as text, so that core's code
# names no plugin and the defaults still hold wherever the library is installed.
set(REFINERY_DEFAULTS_YAML "${PROJECT_SOURCE_DIR}/examples/defaults.yaml")
refinery_embed_text(defaults_source FILE "${REFINERY_DEFAULTS_YAML}" SYMBOL kDefaultConfigText)

add_library(refinery_core SHARED ${REFINERY_CORE_SOURCES} ${REFINERY_CORE_HEADERS}
  "${defaults_source}")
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
# Consumers of the installed package compile its headers as C++17 too.
target_compile_features(refinery_core PUBLIC cxx_std_17)
target_link_libraries(refinery_core
  PUBLIC Eigen3::Eigen yaml-cpp Boost::headers Boost::filesystem
  PRIVATE fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads
          urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2 assimp::assimp)
target_compile_definitions(refinery_core PRIVATE
  REFINERY_PLUGIN_SUBDIR="${REFINERY_PLUGIN_SUBDIR}"
  REFINERY_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${REFINERY_PLUGIN_SUBDIR}")
refinery_set_warnings(refinery_core)

configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/include/refinery/version.h" @ONLY)

# Installed as <prefix>/lib/librefinery_core.so with its headers (and the generated
# version.h) under <prefix>/include; exported as refinery::core (see sdk/CMakeLists.txt).
install(TARGETS refinery_core EXPORT RefineryTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES "${REFINERY_DEFAULTS_YAML}" DESTINATION ${CMAKE_INSTALL_DATADIR}/refinery)
install(DIRECTORY include/ "${CMAKE_CURRENT_BINARY_DIR}/include/"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
