# The pick-place interface layer of [F4]: scenario generators, the generated PDDL with
# failure facts, the operators through PickPlaceRefinement, replanning that moves an
# obstruction, and `refinery run`. Plugins come from the build tree (REFINERY_PLUGIN_DIR).
refinery_add_test(pick_place_test SOURCES scenarios_test.cpp problem_pddl_test.cpp)
add_dependencies(pick_place_test ff_task)
