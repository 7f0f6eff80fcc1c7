# Google Benchmark micro-benchmarks: every bench_<topic>.cpp goes into one executable,
# build/bin/refinery-microbench.
if(REFINERY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB REFINERY_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
  add_executable(refinery-microbench ${REFINERY_BENCH_SOURCES})
  target_link_libraries(refinery-microbench PRIVATE refinery::core benchmark::benchmark
                                                    benchmark::benchmark_main)
  target_compile_definitions(refinery-microbench PRIVATE REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(refinery-microbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                       "${PROJECT_BINARY_DIR}/bin")
  refinery_set_warnings(refinery-microbench)
endif()
