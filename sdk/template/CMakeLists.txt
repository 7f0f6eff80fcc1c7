# A Refinery sampler plugin built outside Refinery's tree: copy this folder, rename the
# plugin, and build it against an installed Refinery:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/refinery/prefix
#   cmake --build build && ctest --test-dir build
#   /path/to/refinery/prefix/bin/refinery run build/scenario1_ring.yaml
#
# docs/writing-plugins.md (in Refinery's repository) walks through it.
cmake_minimum_required(VERSION 3.25)
project(refinery_ring_sampler LANGUAGES CXX)

# refinery::core, refinery::sdk and refinery_add_plugin().
find_package(Refinery 0.1 REQUIRED)

# librefinery_ring.so in this build folder: hidden visibility, the plugin ABI symbol, the
# registration section. Add LINK_LIBRARIES for whatever else your sampler needs.
refinery_add_plugin(ring SOURCES ring_sampler.cpp)

# A run config for the paper's scenario 1 that uses the plugin, written next to it so that
# its `plugin_paths: [.]` finds it; the robot and the domain come from Refinery's examples.
configure_file(scenario1_ring.yaml.in "${CMAKE_CURRENT_BINARY_DIR}/scenario1_ring.yaml" @ONLY)

# The SDK's sampler conformance suite, run on the built plugin.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(ring_sampler_test ring_sampler_test.cpp)
target_link_libraries(ring_sampler_test PRIVATE refinery::sdk GTest::gtest GTest::gtest_main)
target_compile_definitions(ring_sampler_test PRIVATE RING_PLUGIN_DIR="$<TARGET_FILE_DIR:ring>")
add_dependencies(ring_sampler_test ring)
gtest_discover_tests(ring_sampler_test)
