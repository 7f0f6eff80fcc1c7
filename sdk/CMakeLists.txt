# refinery::sdk — what a plugin author compiles against: the registration macros (and,
# later, the conformance test suites), on top of refinery::core.
add_library(refinery_sdk INTERFACE)
add_library(refinery::sdk ALIAS refinery_sdk)
set_target_properties(refinery_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(refinery_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(refinery_sdk INTERFACE refinery::core)
