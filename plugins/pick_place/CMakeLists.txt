# The pick-place domain (the paper's interface layer): its PDDL and its registration, on the
# manipulation library (plugins/manipulation), which holds everything else.
refinery_embed_text(pick_place_pddl FILE "${CMAKE_CURRENT_SOURCE_DIR}/pick_place.pddl"
                    SYMBOL kPickPlacePddl)
refinery_embed_text(pick_place_fixed_base_pddl
                    FILE "${CMAKE_CURRENT_SOURCE_DIR}/pick_place_fixed_base.pddl"
                    SYMBOL kPickPlaceFixedBasePddl)
refinery_add_plugin(pick_place SOURCES pick_place_plugin.cpp "${pick_place_pddl}"
  "${pick_place_fixed_base_pddl}"
  LINK_LIBRARIES manipulation_objects)
