# The Panda takes can1 from among four posts (panda_boxed_in.yaml): only from above.
robot: ../../../examples/models/panda/panda.urdf
domain: {plugin: pick_place, grasps: [side, top]}
problem: {scene: panda_boxed_in.yaml, object: can1, region: target}
plugins:
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: baseline, top_grasps: true}
    putdown_pose: {plugin: baseline}
refinement: {algorithm: backtracking, max_iterations: 200, max_replans: 3, time_limit: 60}
