# The manipulation library: what the pick_place and stack domains share, and neither owns —
# the robot's arms and their IK, reach (what the robot reaches from where), the operators
# (base motion, grasp, putdown into a region or onto an object, the idle arm moved out of the
# way), binding a plan to them, world sync, validation, the problems' PDDL and the scenario
# generators. Not a plugin: an object library that each domain plugin links, with the
# domain's own PDDL, problem reader and registration beside it; the tests link it too.
# #include "manipulation/operators.h" from the domains and the tests.
refinery_add_plugin_objects(manipulation_objects INCLUDE_DIR "${PROJECT_SOURCE_DIR}/plugins"
  SOURCES
    arm_reach.cpp
    idle_arms.cpp
    manipulation_domain.cpp
    manipulation_plan.cpp
    move_base_operator.cpp
    operator_support.cpp
    operators.cpp
    reach.cpp
    robot_start.cpp
    scenarios.cpp
    straight_pieces.cpp
    symbols.cpp
    validation.cpp
    world_sync.cpp)
