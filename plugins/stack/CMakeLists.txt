# The stack domain: objects onto objects (towers), built on the pick-place domain's
# operators, reach and validation (pick_place_objects). The problem reader and PDDL writer
# are an object library for tests/stack.
refinery_embed_text(stack_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/stack.pddl" SYMBOL kStackPddl)
refinery_embed_text(stack_fixed_base_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/stack_fixed_base.pddl"
                    SYMBOL kStackFixedBasePddl)
refinery_add_plugin_objects(stack_objects SOURCES stack_problem.cpp LINK_LIBRARIES pick_place_objects)

refinery_add_plugin(stack SOURCES stack_domain.cpp "${stack_pddl}" "${stack_fixed_base_pddl}"
  LINK_LIBRARIES stack_objects pick_place_objects)
