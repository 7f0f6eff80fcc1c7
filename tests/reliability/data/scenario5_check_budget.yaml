# Scenario 5 (the base must move) with a collision-check budget so small that many searches
# end by it (tests/reliability/determinism_test.cpp): those searches, and so the run, must
# still be the same every time. The time limit is far away, so that even a sanitizer build
# reaches the budget first.
robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 5}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 2000, time_limit: 120}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 200, max_replans: 5, time_limit: 600}
