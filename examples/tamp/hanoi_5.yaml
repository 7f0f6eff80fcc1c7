# Tower of Hanoi, 5 discs (scenes/hanoi_5.yaml): 31 moves at the least.
# Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
# A base motion that fails with an arm (or the disc it holds) in a tower tucks the arms and
# carries the disc close, and drives again (docs/domains.md, "Tucking only when needed"):
# hanoi_5 solved 3 of 10 seeds without it, 10 of 10 with it.
domain: {plugin: stack, posture_retries: 5, cartesian_step: 0.02, base_motion_arms: {free: tucked_apart, holding: carry, when: needed}}
problem: {scene: scenes/hanoi_5.yaml, tower: [d1, d2, d3, d4, d5], region: peg3}  # top first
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
