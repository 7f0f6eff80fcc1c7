# The pick-place domain plugin: scenario generators, the generated PDDL with failure facts
# and multi-object goals, reach, the operators through ManipulationPlan, replanning that
# moves an obstruction, arms tucked for base motion, grasps from above, and `refinery run`. The tests link the plugin's objects; plugins
# come from the build tree (REFINERY_PLUGIN_DIR).
refinery_add_test(pick_place_test LABELS sanitize SOURCES scenarios_test.cpp problem_pddl_test.cpp
  reach_test.cpp LINK_LIBRARIES manipulation_objects)
refinery_add_test(pick_place_robot_start_test LABELS sanitize SOURCES robot_start_test.cpp
  LINK_LIBRARIES stack_objects manipulation_objects)
refinery_add_test(pick_place_operators_test LABELS sanitize SOURCES operators_test.cpp
  tool_pose_test.cpp LINK_LIBRARIES manipulation_objects)
refinery_add_test(pick_place_replanning_test LABELS sanitize SOURCES replanning_test.cpp
  base_motion_arms_test.cpp top_grasp_test.cpp LINK_LIBRARIES manipulation_objects refinery_app)
refinery_add_test(pick_place_cli_test LABELS sanitize SOURCES cli_run_test.cpp)
