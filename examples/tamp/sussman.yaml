# The Sussman anomaly (scenes/sussman.yaml): C on A at the start; build A on B on C.
# Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack, posture_retries: 5, cartesian_step: 0.02}
problem: {scene: scenes/sussman.yaml, tower: [A, B, C]}  # top first: A on B on C
seed: 1
plugins:
  task_planner: {plugin: ff, time_limit: 3}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 20000, time_limit: 2.0}
  # The arms, and what they hold, keep 2 mm from each other (docs/collision.md): without it
  # two arms passing close between two checked states grazed in FCL's re-check.
  collision_world: {plugin: bullet, padding: 0.004, self_padding: 0.002,
                    self_padding_groups: [left_arm, right_arm]}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
