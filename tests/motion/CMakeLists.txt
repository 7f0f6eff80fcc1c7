# The "ompl" motion planner, through the PluginLoader, with both collision plugins: on a
# small mobile arm written by the fixture, and on pr2_lite at the paper's table.
refinery_add_test(ompl_planner_test SOURCES ompl_planner_test.cpp ompl_settings_test.cpp
  pr2_lite_motion_test.cpp base_shortcut_test.cpp)
add_dependencies(ompl_planner_test ompl_motion bullet_collision fcl_collision)
# The MoveIt PlanningScene and MotionPlanRequest readers (core), on the shipped Panda.
refinery_add_test(moveit_yaml_test LABELS sanitize SOURCES moveit_yaml_test.cpp)
# `refinery motion` on examples/motion (a MoveIt scene and request for the Panda).
refinery_add_test(cli_motion_test SOURCES cli_motion_test.cpp)
