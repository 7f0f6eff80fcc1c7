# PDDL parsing, grounding, validation, the FF search, the ff/external plugins and
# `refinery plan`.
refinery_add_test(pddl_test LABELS sanitize SOURCES parser_test.cpp validator_test.cpp search_test.cpp
  plan_shortening_test.cpp relaxed_plan_test.cpp atom_set_test.cpp
  benchmarks_test.cpp LINK_LIBRARIES ff_task_objects)
refinery_add_test(pddl_plugins_test LABELS sanitize SOURCES plugins_test.cpp cli_plan_test.cpp)
# The CLI and the plugins must be built for the tests that run them.
add_dependencies(pddl_plugins_test refinery ff_task external_task)
