# The "ompl" motion planner, through the PluginLoader, with both collision plugins: on a
# small mobile arm written by the fixture, and on pr2_lite at the paper's table.
refinery_add_test(ompl_planner_test SOURCES ompl_planner_test.cpp ompl_settings_test.cpp
  pr2_lite_motion_test.cpp base_shortcut_test.cpp)
add_dependencies(ompl_planner_test ompl_motion bullet_collision fcl_collision)
# The ompl plugin's angle wrapping against OMPL's own SO2 bounds.
refinery_add_test(ompl_angles_test LABELS sanitize SOURCES angles_test.cpp
  LINK_LIBRARIES refinery::ompl)
target_include_directories(ompl_angles_test PRIVATE "${PROJECT_SOURCE_DIR}/plugins/ompl_motion")
# The MoveIt PlanningScene and MotionPlanRequest readers (core), on the shipped Panda.
refinery_add_test(moveit_yaml_test LABELS sanitize SOURCES moveit_yaml_test.cpp)
# `refinery motion` on examples/motion (a MoveIt scene and request for the Panda).
refinery_add_test(cli_motion_test SOURCES cli_motion_test.cpp)
# `refinery bench motion` on four of MotionBenchMaker's Panda problems (examples/motion/mbm_panda).
refinery_add_test(cli_bench_motion_test SOURCES cli_bench_motion_test.cpp)
# The motion bench's summary arithmetic (refinery_app).
refinery_add_test(motion_bench_summary_test SOURCES motion_bench_summary_test.cpp LINK_LIBRARIES refinery_app)
