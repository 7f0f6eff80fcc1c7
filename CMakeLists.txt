cmake_minimum_required(VERSION 3.25)
project(Refinery VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Task and motion planning by plan refinement with learned proposal distributions")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REFINERY_WERROR "Treat warnings in Refinery's own code as errors (CI builds)" OFF)
option(REFINERY_BUILD_TESTS "Build the test suite" ON)
option(REFINERY_BUILD_BENCHMARKS "Build the micro-benchmarks" ON)
option(REFINERY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REFINERY_BUILD_APPS "Build the applications (apps/): the `refinery` executable and its library" ON)
option(REFINERY_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only) instead of the tests" OFF)
# The instruction set everything is compiled for: empty, the compiler's portable default
# (SSE2 on x86-64); "native" or e.g. "x86-64-v3" (AVX2, FMA) widens the spheres world's
# SIMD lanes (4 floats with SSE2, 8 with AVX2, 16 with AVX-512: docs/collision.md), and the
# binaries then run only on CPUs that have those instructions. One flag for every target:
# Eigen's alignment and xsimd's batch types must agree across the libraries and plugins.
set(REFINERY_MARCH "" CACHE STRING "-march= for every target (empty: the compiler's default)")
if(REFINERY_MARCH)
  add_compile_options(-march=${REFINERY_MARCH})
endif()
# The Python module (python/). Off by default in sanitizer and fuzz builds: an extension
# built with ASan cannot be imported by an interpreter that was not.
if(REFINERY_SANITIZE OR REFINERY_BUILD_FUZZERS)
  set(REFINERY_PYTHON_DEFAULT OFF)
else()
  set(REFINERY_PYTHON_DEFAULT ON)
endif()
option(REFINERY_BUILD_PYTHON "Build the Python module `refinery` (pybind11) into build/python"
       ${REFINERY_PYTHON_DEFAULT})

# The executable lands in build/bin, the plugins in build/lib/refinery/plugins: the
# loader looks in ../lib/refinery/plugins relative to the executable, so the build tree
# and an installed prefix have the same shape and need no environment variable.
include(GNUInstallDirs)
# Bumped whenever an interface, a value type passed across the plugin boundary, or the
# registration scheme changes (core/version.h and RefineryConfig.cmake carry it).
set(REFINERY_PLUGIN_ABI_VERSION 8)
set(REFINERY_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/refinery/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(REFINERY_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${REFINERY_PLUGIN_SUBDIR}")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake" "${PROJECT_SOURCE_DIR}/sdk/cmake")
include(RefineryDependencies)
include(RefineryWarnings)
include(RefineryPlugin)
include(RefineryEmbed)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(REFINERY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(REFINERY_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "REFINERY_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
  endif()
  # Everything is instrumented for coverage and checked by ASan+UBSan; only the fuzz
  # targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(sdk)
add_subdirectory(plugins)
# The applications (apps/) build on the installed shape of core and the plugins; core itself
# needs none of what they need (three.js for the replay, Chromium and Slurm for their tests).
if(REFINERY_BUILD_APPS)
  add_subdirectory(apps)
elseif(REFINERY_BUILD_PYTHON OR (REFINERY_BUILD_TESTS AND NOT REFINERY_BUILD_FUZZERS))
  message(FATAL_ERROR "REFINERY_BUILD_PYTHON and REFINERY_BUILD_TESTS need REFINERY_BUILD_APPS=ON "
                      "(the module and the tests use the applications' library and the CLI)")
endif()
if(REFINERY_BUILD_PYTHON)
  include(RefineryPython)
  add_subdirectory(python)
endif()

if(REFINERY_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(REFINERY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
