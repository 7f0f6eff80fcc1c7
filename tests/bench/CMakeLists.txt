# `refinery bench` (Table I): the table arithmetic and the protocol's seeds in core, and the
# command end to end on the example's --quick numbers.
refinery_add_test(bench_table_test SOURCES bench_table_test.cpp bench_plan_test.cpp)
add_dependencies(bench_table_test learned_samplers)
# These run real scenarios: the executable and its plugins must be built.
refinery_add_test(cli_bench_test SOURCES cli_bench_test.cpp)
add_dependencies(cli_bench_test refinery ff_task ompl_motion bullet_collision baseline_samplers
  learned_samplers)
