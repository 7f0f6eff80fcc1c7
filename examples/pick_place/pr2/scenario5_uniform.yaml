# The real PR2, paper scenario 5 with uniform samplers and randomized refinement (the ablation U).
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over the table from about 0.8 m
problem: {scenario: paper, number: 5, layout: reach}  # the can where the arms reach it, the table round it
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}  # the check budget ends a search alike on any machine
  collision_world: {plugin: fcl, padding: 0.004}  # FCL: 4x Bullet on these meshes (docs/collision.md); plans keep 4 mm clear
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
    base_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 200, max_replans: 5, time_limit: 120}
