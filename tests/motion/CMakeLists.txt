# The "ompl" motion planner, through the PluginLoader, with both collision plugins.
refinery_add_test(ompl_planner_test SOURCES ompl_planner_test.cpp LINK_LIBRARIES refinery::sdk)
add_dependencies(ompl_planner_test ompl_motion bullet_collision fcl_collision)
