# The pick-place domain (the paper's interface layer) and what the stack domain reuses of
# it. Everything but the registration is an object library, so that tests/pick_place and
# plugins/stack can link the operators, scenarios and symbols directly.
refinery_embed_text(pick_place_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/pick_place.pddl"
                    SYMBOL kPickPlacePddl)
refinery_embed_text(pick_place_fixed_base_pddl
                    FILE "${CMAKE_CURRENT_SOURCE_DIR}/pick_place_fixed_base.pddl"
                    SYMBOL kPickPlaceFixedBasePddl)
# #include "pick_place/operators.h" from here, from plugins/stack and from the tests.
refinery_add_plugin_objects(pick_place_objects INCLUDE_DIR "${PROJECT_SOURCE_DIR}/plugins"
  SOURCES
    arm_reach.cpp
    idle_arms.cpp
    move_base_operator.cpp
    operator_support.cpp
    operators.cpp
    pick_place_domain.cpp
    pick_place_refinement.cpp
    reach.cpp
    robot_start.cpp
    scenarios.cpp
    symbols.cpp
    validation.cpp
    world_sync.cpp)

refinery_add_plugin(pick_place SOURCES pick_place_plugin.cpp "${pick_place_pddl}"
  "${pick_place_fixed_base_pddl}"
  LINK_LIBRARIES pick_place_objects)
