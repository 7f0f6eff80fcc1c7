# libFuzzer targets (clang only): REFINERY_BUILD_FUZZERS=ON, the `fuzz` preset, build-fuzz/.
# Each target gets a seed corpus (examples/ and tests/bad_inputs/) in build-fuzz/fuzz/seeds/
# and a ctest of the same name that fuzzes for REFINERY_FUZZ_SECONDS (label `fuzz`); a crash,
# a leak, a sanitizer report or an exception other than refinery::Error fails it, and
# libFuzzer writes the input to build-fuzz/fuzz/artifacts/.
if(NOT REFINERY_BUILD_FUZZERS)
  return()
endif()

set(REFINERY_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz ctest runs its target")
set(fuzz_dir "${PROJECT_BINARY_DIR}/fuzz")
file(MAKE_DIRECTORY "${fuzz_dir}/artifacts")
add_custom_target(refinery_fuzzers)

# refinery_add_fuzzer(NAME SOURCES src... SEEDS file...)
function(refinery_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;SEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE refinery::core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${fuzz_dir}")
  refinery_set_warnings(${name})
  add_dependencies(refinery_fuzzers ${name})
  set(seeds "${fuzz_dir}/seeds/${name}")
  file(REMOVE_RECURSE "${seeds}")
  file(MAKE_DIRECTORY "${seeds}" "${fuzz_dir}/corpus/${name}")
  file(COPY ${ARG_SEEDS} DESTINATION "${seeds}")
  # New inputs go to corpus/<name> (kept between runs); the seeds are only read.
  add_test(NAME ${name}
    COMMAND ${name} -max_total_time=${REFINERY_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=2048
            -print_final_stats=1 "-artifact_prefix=${fuzz_dir}/artifacts/${name}-"
            "${fuzz_dir}/corpus/${name}" "${seeds}"
    WORKING_DIRECTORY "${fuzz_dir}")
  math(EXPR limit "${REFINERY_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT ${limit}
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

set(src "${PROJECT_SOURCE_DIR}")
file(GLOB pddl_seeds "${src}/plugins/pick_place/*.pddl" "${src}/plugins/stack/*.pddl" "${src}/tests/bad_inputs/pddl/*.pddl"
     "${src}/tests/reliability/data/*.pddl")
# Domain and problem in one input, split at the line ";;;; problem" (see fuzz_pddl.cpp).
set(pair "${fuzz_dir}/pairs")
file(MAKE_DIRECTORY "${pair}")
file(READ "${src}/tests/bad_inputs/pddl/domain.pddl" tiny_domain)
file(READ "${src}/tests/bad_inputs/pddl/problem.pddl" tiny_problem)
file(WRITE "${pair}/tiny_pair.pddl" "${tiny_domain}\n;;;; problem\n${tiny_problem}")
file(READ "${src}/tests/reliability/data/switches_domain.pddl" switches_domain)
file(READ "${src}/tests/reliability/data/switches_problem.pddl" switches_problem)
file(WRITE "${pair}/switches_pair.pddl" "${switches_domain}\n;;;; problem\n${switches_problem}")
refinery_add_fuzzer(fuzz_pddl SOURCES fuzz_pddl.cpp
  SEEDS ${pddl_seeds} "${pair}/tiny_pair.pddl" "${pair}/switches_pair.pddl")

file(GLOB config_seeds "${src}/examples/pick_place/*.yaml" "${src}/tests/bad_inputs/config/*.yaml"
     "${src}/tests/bad_inputs/plugin/*.yaml" "${src}/tests/bad_inputs/weights/*.yaml"
     "${src}/tests/bad_inputs/scene/run_*.yaml")
refinery_add_fuzzer(fuzz_run_config SOURCES fuzz_run_config.cpp SEEDS ${config_seeds})

file(GLOB scene_seeds "${src}/examples/scenes/*.yaml" "${src}/tests/bad_inputs/scene/*.yaml"
     "${src}/tests/reliability/data/*.yaml")
list(FILTER scene_seeds EXCLUDE REGEX "/run_[^/]*$")
refinery_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp SEEDS ${scene_seeds})

file(GLOB weights_seeds "${src}/examples/pick_place/weights/*.yaml"
     "${src}/tests/bad_inputs/weights/*.yaml")
refinery_add_fuzzer(fuzz_weights SOURCES fuzz_weights.cpp SEEDS ${weights_seeds})
# The learned sampler's load() is fuzzed too: link its objects (not the plugin module).
target_link_libraries(fuzz_weights PRIVATE learned_samplers_objects)

file(GLOB problem_seeds "${src}/examples/pick_place/*.yaml" "${src}/examples/stack/*.yaml"
     "${src}/tests/bad_inputs/config/*.yaml" "${src}/tests/pick_place/data/run_*.yaml")
refinery_add_fuzzer(fuzz_problem SOURCES fuzz_problem.cpp SEEDS ${problem_seeds})
# The problem readers live in the domain plugins: link their objects (not the modules).
target_link_libraries(fuzz_problem PRIVATE stack_objects manipulation_objects)
target_compile_definitions(fuzz_problem PRIVATE REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB moveit_seeds "${src}/examples/motion/*.yaml")
refinery_add_fuzzer(fuzz_moveit SOURCES fuzz_moveit.cpp SEEDS ${moveit_seeds})
target_compile_definitions(fuzz_moveit PRIVATE REFINERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
