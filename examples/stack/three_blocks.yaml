# Stack the three blocks of examples/scenes/three_blocks.yaml into one tower: red on green
# on blue. Uniform samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack}
problem: {scene: ../scenes/three_blocks.yaml, tower: [red, green, blue]}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
    base_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
