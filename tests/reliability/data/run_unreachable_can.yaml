# Pathological run (tests/reliability/deadline_test.cpp): limits so generous that only
# --time-limit can end it.
robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: unreachable_can.yaml, object: can1, region: target}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, time_limit: 1.0}
  collision_world: {plugin: bullet}
  samplers:
    grasp_pose: {plugin: uniform}
    putdown_pose: {plugin: uniform}
    base_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 1000000, max_replans: 1000, time_limit: 100000}
