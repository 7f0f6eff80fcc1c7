# `refinery bench` (Table I): the table arithmetic and the protocol's seeds (refinery_app), and the
# command end to end on the example's --quick numbers.
refinery_add_test(bench_table_test SOURCES bench_table_test.cpp bench_plan_test.cpp bench_shard_test.cpp
  bench_sweep_test.cpp bench_named_test.cpp training_curves_test.cpp
  LINK_LIBRARIES refinery_app)
# These run real scenarios: the executable and its plugins must be built.
refinery_add_test(cli_bench_test SOURCES cli_bench_test.cpp)
# --shard, bench merge, --resume, --ompl-log, bench compare, end to end ([G6]).
refinery_add_test(cli_bench_shard_test SOURCES cli_bench_shard_test.cpp)
# Named scenarios, overrides and the ladder end to end: a bench of 8 short runs.
refinery_add_test(cli_bench_named_test SOURCES cli_bench_named_test.cpp)
# A real single-node Slurm (started and stopped by the script, as root): the --quick array
# of examples/bench/slurm/ merged equals the unsharded run. Skips without root or Slurm.
add_test(NAME bench_slurm_test
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh" "$<TARGET_FILE:refinery>"
          "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/examples/bench/table1.yaml")
set_tests_properties(bench_slurm_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
