# The pick-place interface layer of [F4]: scenario generators, the generated PDDL with
# failure facts, the operators through PickPlaceRefinement, replanning that moves an
# obstruction, and `refinery run`. Plugins come from the build tree (REFINERY_PLUGIN_DIR).
refinery_add_test(pick_place_test LABELS sanitize SOURCES scenarios_test.cpp problem_pddl_test.cpp)
refinery_add_test(pick_place_operators_test LABELS sanitize SOURCES operators_test.cpp)
refinery_add_test(pick_place_replanning_test LABELS sanitize SOURCES replanning_test.cpp)
refinery_add_test(pick_place_cli_test LABELS sanitize SOURCES cli_run_test.cpp)
foreach(test pick_place_test pick_place_operators_test pick_place_replanning_test
        pick_place_cli_test)
  add_dependencies(${test} ff_task ompl_motion bullet_collision fcl_collision baseline_samplers)
endforeach()
add_dependencies(pick_place_cli_test refinery)
