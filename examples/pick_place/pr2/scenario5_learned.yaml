# The real PR2, paper scenario 5 (one obstruction; the robot starts out of reach of the table and must move its base), with learned samplers (L), randomized refinement.
# Train: refinery train examples/pick_place/pr2/scenario5_learned.yaml --out /tmp/pr2_scenario5.yaml
# (refinery bench examples/bench/table1_pr2.yaml trains every batch itself).
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over the table from about 0.8 m
problem: {scenario: paper, number: 5, layout: reach}  # the can where the arms reach it, the table round it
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
refinement: {algorithm: randomized, max_iterations: 200, max_replans: 5, time_limit: 120}
# Chitnis et al. 2016, Sec. VI-A: N = 20, L = 16, epsilon = 4 (scenarios 1-4); N = 60, L = 100, epsilon = 20 (5).
# reward_baseline (not in the paper): without it the rewards here are mostly negative and the
# paper's update drifts theta into IK-infeasible base poses; see docs/learning.md.
# step_size 0.01 (not 0.05): with epsilon = 20 an episode's R(xi) reaches hundreds, and at
# 0.05 one of the first six bench batches diverged (last-quarter mean reward -910; its 5
# test environments all failed). At 0.01 that batch's seed trains to 5/5; see docs/RESULTS.md.
training: {problems: 60, samples_per_problem: 100, episode_length: 20, step_size: 0.01, reward_baseline: true}
