# Google Benchmark micro-benchmarks: one executable, build/bin/refinery-microbench, built
# from every bench_*.cpp here.
if(REFINERY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB refinery_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
  add_executable(refinery-microbench ${refinery_bench_sources})
  target_link_libraries(refinery-microbench PRIVATE refinery::core benchmark::benchmark
                        benchmark::benchmark_main ff_task_objects)
  # Benchmarks share helpers with the tests (tests/collision/plugin_worlds.h, ...).
  target_include_directories(refinery-microbench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/.."
                             "${CMAKE_CURRENT_SOURCE_DIR}/../support")
  target_compile_definitions(refinery-microbench PRIVATE REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REFINERY_PLUGIN_DIR="${REFINERY_PLUGIN_OUTPUT_DIR}")
  set_target_properties(refinery-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  refinery_set_warnings(refinery-microbench)
  # The collision, motion and sampler benchmarks load these plugins.
  add_dependencies(refinery-microbench bullet_collision fcl_collision sphere_collision ompl_motion
                   learned_samplers)
endif()
