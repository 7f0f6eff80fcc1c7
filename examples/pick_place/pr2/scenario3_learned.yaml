# The real PR2, paper scenario 3 (three obstructions), with learned samplers (L), randomized refinement.
# Train: refinery train examples/pick_place/pr2/scenario3_learned.yaml --out /tmp/pr2_scenario3.yaml
# (refinery bench examples/bench/table1_pr2.yaml trains every batch itself).
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place}
problem: {scenario: paper, number: 3, layout: reach}  # the can where the arms reach it, the table round it
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}  # the check budget ends a search alike on any machine
  collision_world: {plugin: fcl, padding: 0.004}  # FCL: 4x Bullet on these meshes (docs/collision.md); plans keep 4 mm clear
  samplers:
    grasp_pose:
      plugin: learned
      features: [target_distance, obstruction_distance, obstruction_approach, height, rbf, putdown_alignment]
    putdown_pose:
      plugin: learned
      features: [target_distance, obstruction_distance, obstruction_approach, height, rbf, grasp_alignment]
    base_pose:
      plugin: learned
      features: [target_distance, obstruction_distance, obstruction_approach, rbf, base_alignment]
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
# Chitnis et al. 2016, Sec. VI-A: N = 20, L = 16, epsilon = 4 (scenarios 1-4); N = 60, L = 100, epsilon = 20 (5).
training: {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05}
