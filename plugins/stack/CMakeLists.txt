# The stack domain: objects onto objects (towers), built on the pick-place domain's
# operators, reach and validation (pick_place_objects). The problem reader and PDDL writer
# are an object library for tests/stack.
refinery_embed_text(stack_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/stack.pddl" SYMBOL kStackPddl)
add_library(stack_objects OBJECT stack_problem.cpp)
target_link_libraries(stack_objects PUBLIC pick_place_objects)
set_target_properties(stack_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(stack_objects PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
refinery_set_warnings(stack_objects)

refinery_add_plugin(stack SOURCES stack_domain.cpp "${stack_pddl}"
  LINK_LIBRARIES stack_objects pick_place_objects)
