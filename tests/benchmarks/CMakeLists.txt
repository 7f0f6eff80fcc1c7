# Google Benchmark micro-benchmarks: every bench_*.cpp here goes into one executable,
# build/bin/refinery-microbench. Sources include the tests' shared headers ("motion/...").
if(NOT REFINERY_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
add_executable(refinery-microbench ${bench_sources})
target_link_libraries(refinery-microbench PRIVATE refinery::core benchmark::benchmark
  benchmark::benchmark_main)
target_include_directories(refinery-microbench PRIVATE "${PROJECT_SOURCE_DIR}/tests"
  "${PROJECT_SOURCE_DIR}/tests/support")
target_compile_definitions(refinery-microbench PRIVATE
  REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REFINERY_PLUGIN_DIR="${REFINERY_PLUGIN_OUTPUT_DIR}")
set_target_properties(refinery-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# The plugins the benchmarks load at run time.
foreach(plugin IN ITEMS ompl_motion bullet_collision fcl_collision)
  if(TARGET ${plugin})
    add_dependencies(refinery-microbench ${plugin})
  endif()
endforeach()
if(COMMAND refinery_set_warnings)
  refinery_set_warnings(refinery-microbench)
endif()
