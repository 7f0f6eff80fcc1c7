# The pick-place domain plugin end to end: replanning that moves an obstruction, arms tucked
# for base motion, grasps from above, and `refinery run`. The manipulation library's own
# tests are in tests/manipulation. Plugins come from the build tree (REFINERY_PLUGIN_DIR).
refinery_add_test(pick_place_replanning_test LABELS sanitize SOURCES replanning_test.cpp
  base_motion_arms_test.cpp top_grasp_test.cpp LINK_LIBRARIES manipulation_objects refinery_app)
refinery_add_test(pick_place_cli_test LABELS sanitize SOURCES cli_run_test.cpp)
