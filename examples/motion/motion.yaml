# The plugins of `refinery motion --config`: OMPL's RRTConnect in a Bullet world (the keys
# and settings of a run config's plugins.motion_planner and plugins.collision_world).
motion_planner: {plugin: ompl, planner: RRTConnect, time_limit: 5.0}
collision_world: {plugin: bullet}
