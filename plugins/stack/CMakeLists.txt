# The stack domain: objects onto objects (towers), on the manipulation library
# (plugins/manipulation: operators, reach, validation). The problem reader and PDDL writer
# are an object library for tests/stack.
refinery_embed_text(stack_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/stack.pddl" SYMBOL kStackPddl)
refinery_embed_text(stack_fixed_base_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/stack_fixed_base.pddl"
                    SYMBOL kStackFixedBasePddl)
refinery_add_plugin_objects(stack_objects SOURCES stack_problem.cpp LINK_LIBRARIES manipulation_objects)

refinery_add_plugin(stack SOURCES stack_domain.cpp "${stack_pddl}" "${stack_fixed_base_pddl}"
  LINK_LIBRARIES stack_objects manipulation_objects)
