# The plugins for MotionBenchMaker's Panda problems in the sphere world (docs/RESULTS.md,
# "Motion planning on MotionBenchMaker's Panda problems"): OMPL's RRTConnect with a range of
# 1.5 rad (OMPL's default is a fifth of the space's extent, about 2.6 rad for the Panda's
# seven joints; the shorter steps cut p95 about 4x), and the final re-check at 0.01 rad,
# the density `bench motion` re-validates at, so that no path grazes an obstacle between
# its checks.
#   refinery bench motion DIR --robot examples/models/panda_spherized/panda_spherized.urdf \
#     --srdf examples/models/panda_spherized/panda_spherized.srdf --group panda_arm \
#     --config examples/motion/mbm_spheres.yaml --out OUT
motion_planner: {plugin: ompl, planner: RRTConnect, time_limit: 5.0, resolution: 0.01, planner_params: {range: 1.5}}
collision_world: {plugin: spheres}
