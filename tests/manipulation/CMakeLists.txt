# The manipulation library both domains share (plugins/manipulation): scenario generators,
# the generated PDDL with failure facts and multi-object goals, reach, the robot's start,
# and the operators through ManipulationPlan. The tests link the library's objects; plugins
# come from the build tree (REFINERY_PLUGIN_DIR). pick_place_fixture.h and
# valid_in_both_plugins.h also serve tests/pick_place and tests/stack.
refinery_add_test(manipulation_test LABELS sanitize SOURCES scenarios_test.cpp problem_pddl_test.cpp
  reach_test.cpp LINK_LIBRARIES manipulation_objects)
refinery_add_test(manipulation_robot_start_test LABELS sanitize SOURCES robot_start_test.cpp
  LINK_LIBRARIES stack_objects manipulation_objects)
refinery_add_test(manipulation_operators_test LABELS sanitize SOURCES operators_test.cpp
  tool_pose_test.cpp straight_pieces_test.cpp LINK_LIBRARIES manipulation_objects)
