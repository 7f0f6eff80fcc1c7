# Blocks world, 10 cubes (scenes/blocks_10.yaml): unstack the two starting stacks and build one
# tower, block_a at the bottom.
# Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
# The arm that reached the last block drives with the base as it is unless it would run
# into the tower the base drives up to: then both arms tuck first (docs/domains.md), into
# `tucked_apart`, which keeps them 1.5 cm apart (in `tucked` they are under 1 mm apart).
domain: {plugin: stack, posture_retries: 5, cartesian_step: 0.02, base_motion_arms: {free: tucked_apart, holding: carry, when: needed}}
problem: {scene: scenes/blocks_10.yaml, tower: [block_j, block_i, block_h, block_g, block_f, block_e, block_d, block_c, block_b, block_a]}  # top first
seed: 1
plugins:
  task_planner: {plugin: ff, time_limit: 3}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 20000, time_limit: 2.0}
  # The arms, and what they hold, keep 2 mm from each other (docs/collision.md), as in the
  # other problems: with `tucked` and no margin, 4 of 20 solutions grazed in FCL's re-check.
  collision_world: {plugin: bullet, padding: 0.004, self_padding: 0.002,
                    self_padding_groups: [left_arm, right_arm]}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
