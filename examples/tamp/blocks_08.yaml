# Blocks world, 8 cubes (scenes/blocks_08.yaml): unstack the two starting stacks and build one
# tower, block_a at the bottom.
# Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
# The arm that reached the last block drives with the base as it is unless it would run
# into the tower the base drives up to: then both arms tuck first (docs/domains.md).
domain: {plugin: stack, posture_retries: 5, base_motion_arms: {free: tucked, holding: carry, when: needed}}
problem: {scene: scenes/blocks_08.yaml, tower: [block_h, block_g, block_f, block_e, block_d, block_c, block_b, block_a]}  # top first
seed: 1
plugins:
  task_planner: {plugin: ff, time_limit: 3}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 20000, time_limit: 2.0}
  # No clearance between the arms, unlike the other problems: the tucked arms it drives
  # with sit less than 1 mm apart (l_upper_arm_link ~ r_wrist_flex_link).
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
