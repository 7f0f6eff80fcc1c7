# The SDK: its conformance suites on the in-tree plugins (the collision-world suite runs in
# tests/collision), and the install test (install into a temporary prefix, build the
# out-of-tree plugin template against it, run its tests and the installed CLI with it).
refinery_add_test(sdk_conformance_test
  SOURCES sampler_conformance_test.cpp planner_conformance_test.cpp
  LINK_LIBRARIES refinery::sdk)
refinery_add_test(sdk_domain_conformance_test SOURCES domain_conformance_test.cpp
  LINK_LIBRARIES refinery::sdk)
add_dependencies(sdk_conformance_test baseline_samplers ompl_motion bullet_collision
  fcl_collision ff_task)
# The `learned` sampler ([F5], plugins/learned_samplers) runs both sampler suites once it is
# in the tree.
if(TARGET learned_samplers)
  target_compile_definitions(sdk_conformance_test PRIVATE REFINERY_TEST_LEARNED_SAMPLER=1)
  add_dependencies(sdk_conformance_test learned_samplers)
endif()

# Builds a copy of sdk/template (one plugin source and one test) against a fresh install:
# a minute or so on two busy cores, most of it compiling the template.
set(sdk_install_args "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND sdk_install_args "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
if(REFINERY_SANITIZE)
  # The installed core is instrumented: the template's test must link the runtimes too.
  list(APPEND sdk_install_args "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
string(REPLACE ";" "\\;" sdk_install_args_escaped "${sdk_install_args}")
add_test(NAME sdk_install_test
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DWORK_DIR=${PROJECT_BINARY_DIR}/tests/sdk_install" "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DTEMPLATE_CMAKE_ARGS=${sdk_install_args_escaped}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake")
set_tests_properties(sdk_install_test PROPERTIES TIMEOUT 300 LABELS "install;sdk")
