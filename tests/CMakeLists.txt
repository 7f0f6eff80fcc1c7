# GoogleTest suites, one folder per area (tests/<area>/CMakeLists.txt), run by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared (real robots, IPC benchmarks) find it through this variable;
# .ci/run sets it. Without it they skip with a message.
set(REFINERY_SHARED_DATA "$ENV{REFINERY_SHARED_DATA}" CACHE PATH "Folder with shared test data (robots/, pddl/)")

# refinery_add_test(NAME SOURCES src... [LINK_LIBRARIES lib...] [LABELS label...]
#                   [TIMEOUT seconds])
# LABELS select tests with `ctest -L` (the CI's sanitizer run takes label `sanitize`);
# TIMEOUT is ctest's per-test limit, for tests that run the CLI on pathological input.
function(refinery_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LINK_LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE refinery::core GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json ${ARG_LINK_LIBRARIES})
  # Both spellings work: #include "test_support.h" and #include "support/test_support.h".
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}" "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support")
  target_compile_definitions(${name} PRIVATE
    REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REFINERY_BINARY_DIR="${PROJECT_BINARY_DIR}"
    REFINERY_PLUGIN_DIR="${REFINERY_PLUGIN_OUTPUT_DIR}"
    REFINERY_CLI="$<TARGET_FILE:refinery>")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  # Most suites load plugins from the build tree or run the CLI: both must be built.
  add_dependencies(${name} refinery refinery_all_plugins)
  refinery_set_warnings(${name})
  set(properties "")
  # Only pass a configured value: an empty one would hide the variable of the environment.
  if(REFINERY_SHARED_DATA)
    list(APPEND properties ENVIRONMENT "REFINERY_SHARED_DATA=${REFINERY_SHARED_DATA}")
  endif()
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT "${ARG_TIMEOUT}")
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT test_dirs)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
