# A mug carried from one table to another 1.6 m away (examples/scenes/two_tables.yaml):
# the goal is out of reach from the start, so the plan moves the base; nothing in this
# file asks for that. Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place, base_motion_arms: {free: tucked, holding: carry}}  # tuck to drive, carry what is held
problem: {scene: ../scenes/two_tables.yaml, object: mug, region: shelf_spot}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
