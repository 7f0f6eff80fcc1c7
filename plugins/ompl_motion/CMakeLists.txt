# The "ompl" MotionPlanner: OMPL 1.5 geometric planners on a joint group's state space.
refinery_add_plugin(ompl_motion
  SOURCES ompl_plugin.cpp ompl_settings.cpp planner_registry.cpp group_space.cpp
          ompl_motion_planner.cpp motion_validation.cpp base_shortcut.cpp
  LINK_LIBRARIES refinery::ompl)
