# The pick-place domain (the paper's interface layer) and what the stack domain reuses of
# it. Everything but the registration is an object library, so that tests/pick_place and
# plugins/stack can link the operators, scenarios and symbols directly.
refinery_embed_text(pick_place_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/pick_place.pddl"
                    SYMBOL kPickPlacePddl)
add_library(pick_place_objects OBJECT
  move_base_operator.cpp
  operator_support.cpp
  operators.cpp
  pick_place_domain.cpp
  pick_place_refinement.cpp
  reach.cpp
  scenarios.cpp
  symbols.cpp
  validation.cpp
  world_sync.cpp)
# #include "pick_place/operators.h" from here, from plugins/stack and from the tests.
target_include_directories(pick_place_objects PUBLIC "${PROJECT_SOURCE_DIR}/plugins")
target_link_libraries(pick_place_objects PUBLIC refinery::core)
set_target_properties(pick_place_objects PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(pick_place_objects PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
refinery_set_warnings(pick_place_objects)

refinery_add_plugin(pick_place SOURCES pick_place_plugin.cpp "${pick_place_pddl}"
  LINK_LIBRARIES pick_place_objects)
