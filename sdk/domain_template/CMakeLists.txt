# A Refinery domain plugin built outside Refinery's tree: copy this folder, rename the
# domain, and build it against an installed Refinery:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/refinery/prefix
#   cmake --build build && ctest --test-dir build
#   /path/to/refinery/prefix/bin/refinery run build/visit.yaml
#
# docs/writing-plugins.md (in Refinery's repository) walks through it.
cmake_minimum_required(VERSION 3.25)
project(refinery_visit_domain LANGUAGES CXX)

# refinery::core, refinery::sdk and refinery_add_plugin().
find_package(Refinery 0.1 REQUIRED)

# librefinery_visit.so in this build folder.
refinery_add_plugin(visit SOURCES visit_domain.cpp visit_plan.cpp)

# A run config that uses the plugin, written next to it so that `plugin_paths: [.]` finds it.
configure_file(visit.yaml.in "${CMAKE_CURRENT_BINARY_DIR}/visit.yaml" @ONLY)

# The SDK's domain conformance suite, run on the built plugin with the installed planners,
# collision world and sampler.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(visit_domain_test visit_domain_test.cpp)
target_link_libraries(visit_domain_test PRIVATE refinery::sdk GTest::gtest GTest::gtest_main)
target_compile_definitions(visit_domain_test PRIVATE
  VISIT_PLUGIN_DIR="$<TARGET_FILE_DIR:visit>"
  VISIT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  REFINERY_EXAMPLES_DIR="${Refinery_EXAMPLES_DIR}")
add_dependencies(visit_domain_test visit)
gtest_discover_tests(visit_domain_test)
