# Build a tower of three blocks with learned samplers, randomized refinement.
# Train: refinery train examples/stack/tower_learned.yaml --out examples/stack/weights/tower.yaml
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: stack}
problem: {scenario: tower, blocks: 3}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    grasp_pose:
      plugin: learned
      features: [target_distance, obstruction_distance, obstruction_approach, height, rbf, putdown_alignment]
    putdown_pose:
      plugin: learned
      features: [target_distance, obstruction_distance, obstruction_approach, height, rbf, grasp_alignment]
    base_pose: {plugin: uniform}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 5, time_limit: 120}
# The paper's settings for scenarios 1-4 (Chitnis et al. 2016, Sec. VI-A): N = 20, L = 16, epsilon = 4.
training: {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05}
weights: weights/tower.yaml
