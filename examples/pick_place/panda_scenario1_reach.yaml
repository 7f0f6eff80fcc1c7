# The paper's scenario 1 generator on a fixed-base, one-armed robot: the Franka Panda. The
# generator starts it from its model (docs/robots.md, "Named states"): the arm in `ready`,
# no torso, no base pose. `layout: reach` places the table from the arm's reach: its top at
# the shoulder (0.333 m; the paper's 0.8 m table is above what a Panda on the floor reaches)
# and the can where the arm reaches with 88% of its stretched length (about 0.83 m ahead).
# Scenario 5 would be refused: it needs a base to move. Uniform samplers, randomized
# refinement; grasps from above too, the usual Panda grasp.
robot: ../models/panda/panda.urdf
domain: {plugin: pick_place, grasps: [side, top]}
problem: {scenario: paper, number: 1, layout: reach}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}  # plans keep 4 mm clear; validation uses none
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 60}
