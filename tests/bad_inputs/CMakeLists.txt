# The bad-input corpus (cases.yaml) run through the refinery executable, one ctest per case.
# Hostile plugins are built here, outside the real plugin folder, so `refinery plugins`
# never lists them; cases point REFINERY_PLUGIN_PATH at the folder of the one they need.
set(bad_plugin_root "${PROJECT_BINARY_DIR}/tests/bad_inputs/plugins")
refinery_add_plugin(bad_throwing SOURCES plugin_sources/throwing.cpp
  OUTPUT_DIRECTORY "${bad_plugin_root}/throwing")
refinery_add_plugin(bad_wrong_abi SOURCES plugin_sources/wrong_abi.cpp
  OUTPUT_DIRECTORY "${bad_plugin_root}/wrong_abi" ABI_VERSION 12345)
add_library(bad_not_a_plugin MODULE plugin_sources/not_a_plugin.cpp)
set_target_properties(bad_not_a_plugin PROPERTIES OUTPUT_NAME refinery_bad_not_a_plugin
  PREFIX lib LIBRARY_OUTPUT_DIRECTORY "${bad_plugin_root}/not_a_plugin")

refinery_add_test(bad_inputs_test SOURCES bad_inputs_test.cpp LABELS sanitize)
target_compile_definitions(bad_inputs_test PRIVATE TEST_PLUGIN_ROOT="${bad_plugin_root}")
# GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex> with -fsanitize.
target_compile_options(bad_inputs_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_dependencies(bad_inputs_test refinery bad_throwing bad_wrong_abi bad_not_a_plugin
  ff_task ompl_motion bullet_collision fcl_collision baseline_samplers learned_samplers)
# The cases are listed at build time (test discovery): a new case in cases.yaml rebuilds
# the test so that ctest sees it.
set_property(SOURCE bad_inputs_test.cpp APPEND PROPERTY OBJECT_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/cases.yaml")
