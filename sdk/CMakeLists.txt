# refinery::sdk — what a plugin author compiles against: the registration macros and the
# conformance test suites (header-only, GoogleTest), on top of refinery::core. The plugin
# helper refinery_add_plugin() (cmake/RefineryPlugin.cmake) adds src/plugin_abi.cpp to each
# plugin.
add_library(refinery_sdk INTERFACE)
add_library(refinery::sdk ALIAS refinery_sdk)
set_target_properties(refinery_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(refinery_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(refinery_sdk INTERFACE refinery::core)
# A plugin is compiled for the instruction set core was (REFINERY_MARCH): Eigen's
# alignment of the value types they pass each other depends on it.
if(REFINERY_MARCH)
  target_compile_options(refinery_sdk INTERFACE -march=${REFINERY_MARCH})
endif()

# The CMake package: find_package(Refinery) gives refinery::core, refinery::sdk and
# refinery_add_plugin(). Every path in it is relative to the installed config file, so the
# prefix can be moved (or unpacked elsewhere) after installation.
include(CMakePackageConfigHelpers)
set(REFINERY_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Refinery")
set(REFINERY_EXAMPLES_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/refinery/examples")
install(TARGETS refinery_sdk EXPORT RefineryTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT RefineryTargets NAMESPACE refinery:: DESTINATION "${REFINERY_CMAKE_INSTALL_DIR}")
configure_package_config_file(cmake/RefineryConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/RefineryConfig.cmake"
  INSTALL_DESTINATION "${REFINERY_CMAKE_INSTALL_DIR}"
  PATH_VARS REFINERY_PLUGIN_SUBDIR REFINERY_EXAMPLES_INSTALL_DIR CMAKE_INSTALL_BINDIR)
# The plugin ABI, not the release number, decides whether a plugin loads; SameMinorVersion
# keeps 0.1.x packages apart from 0.2 while the ABI is still young.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/RefineryConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/RefineryConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/RefineryConfigVersion.cmake"
  cmake/RefineryPlugin.cmake
  src/plugin_abi.cpp
  DESTINATION "${REFINERY_CMAKE_INSTALL_DIR}")
# The example robot, domain, scenes and configs, which the plugin template's config uses.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/examples/" DESTINATION "${REFINERY_EXAMPLES_INSTALL_DIR}")
install(DIRECTORY template/ DESTINATION "${CMAKE_INSTALL_DATADIR}/refinery/sdk-template")
install(DIRECTORY domain_template/ DESTINATION "${CMAKE_INSTALL_DATADIR}/refinery/sdk-domain-template")
