# A fixed-base, one-armed robot: the Franka Panda puts can1, behind two obstructions, into
# the red square. No base group, so no base motion and only bp_start; one arm, so one
# grasp and one putdown type (grasp_pose_arm, putdown_pose_arm). The hand approaches along
# its z axis (inferred from the tool frame, panda_grasptarget). Uniform samplers,
# randomized refinement; obstructions in the way are learned as facts and moved.
robot: ../models/panda/panda.urdf
domain: {plugin: pick_place, grasps: [side, top]}  # the usual Panda grasp is from above
problem: {scene: ../scenes/panda_table.yaml, object: can1, region: target}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}  # plans keep 4 mm clear; validation uses none
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 60}
