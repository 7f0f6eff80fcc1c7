# Set the table (examples/scenes/set_table.yaml): three objects, each onto its own mat — a
# goal of three placements; uniform samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem:
  scene: ../scenes/set_table.yaml
  goal:
    - {object: cup, region: cup_mat}
    - {object: bowl, region: bowl_mat}
    - {object: jar, region: jar_mat}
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
