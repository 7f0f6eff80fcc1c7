# Plugin loader tests, with test plugins built here (not in the real plugin folder, so
# `refinery plugins` never lists them). Each folder below holds the libraries of one case.
set(test_plugin_root "${PROJECT_BINARY_DIR}/tests/plugins")
refinery_add_plugin(test_good SOURCES test_plugins/good_plugins.cpp
  OUTPUT_DIRECTORY "${test_plugin_root}/good")
refinery_add_plugin(test_throwing SOURCES test_plugins/throwing_plugins.cpp
  OUTPUT_DIRECTORY "${test_plugin_root}/throwing")
refinery_add_plugin(test_wrong_abi SOURCES test_plugins/wrong_abi_plugin.cpp
  OUTPUT_DIRECTORY "${test_plugin_root}/wrong_abi" ABI_VERSION 999)
refinery_add_plugin(test_no_registrations SOURCES test_plugins/no_registrations.cpp
  OUTPUT_DIRECTORY "${test_plugin_root}/no_registrations")
add_library(test_not_a_plugin MODULE test_plugins/not_a_plugin.cpp)
set_target_properties(test_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${test_plugin_root}/not_a_plugin")
# A plugin that links a library it cannot find at load time (no rpath to it).
add_library(test_dependency SHARED test_plugins/dependency.cpp)
set_target_properties(test_dependency PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${test_plugin_root}/dependency_lib")
refinery_add_plugin(test_missing_dependency SOURCES test_plugins/uses_dependency.cpp
  LINK_LIBRARIES test_dependency OUTPUT_DIRECTORY "${test_plugin_root}/missing_dependency")
set_target_properties(test_missing_dependency PROPERTIES SKIP_BUILD_RPATH ON)

refinery_add_test(plugin_loader_test LABELS sanitize SOURCES plugin_loader_test.cpp cli_plugins_test.cpp
  in_process_factory_test.cpp
  uniform_sampler_test.cpp baseline_sampler_test.cpp)
target_compile_definitions(plugin_loader_test PRIVATE TEST_PLUGIN_ROOT="${test_plugin_root}")
add_dependencies(plugin_loader_test test_good test_throwing test_wrong_abi test_no_registrations
  test_not_a_plugin test_missing_dependency baseline_samplers refinery)
target_link_libraries(plugin_loader_test PRIVATE ${CMAKE_DL_LIBS})
