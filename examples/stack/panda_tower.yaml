# The stack domain on a fixed-base, one-armed robot: the Franka Panda stacks the blocks of
# examples/scenes/panda_blocks.yaml into one tower, red on green on blue, grasping from above
# (side grasps of blocks this close are blocked by their neighbours). Uniform samplers,
# randomized refinement.
robot: ../models/panda/panda.urdf
domain: {plugin: stack, grasps: [side, top]}  # from above: the blocks stand close for a Panda hand
problem: {scene: ../scenes/panda_blocks.yaml, tower: [red, green, blue]}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
