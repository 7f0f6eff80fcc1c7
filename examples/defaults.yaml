# Refinery's defaults: what a run config leaves out of these keys comes from here, and the
# CLI's own defaults (`refinery plan --planner`, `refinery robot --collision`) too. This is
# the only place that names the default plugins; it is built into librefinery_core and
# installed as share/refinery/defaults.yaml. Every key is documented in the README.
domain: {plugin: pick_place}
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect}
  collision_world: {plugin: bullet}
