# `refinery bench` (Table I): the table arithmetic and the protocol's seeds (refinery_app), and the
# command end to end on the example's --quick numbers.
refinery_add_test(bench_table_test SOURCES bench_table_test.cpp bench_plan_test.cpp bench_shard_test.cpp
  LINK_LIBRARIES refinery_app)
# These run real scenarios: the executable and its plugins must be built.
refinery_add_test(cli_bench_test SOURCES cli_bench_test.cpp)
# --shard, bench merge, --resume, --ompl-log, bench compare, end to end ([G6]).
refinery_add_test(cli_bench_shard_test SOURCES cli_bench_shard_test.cpp)
