# One learned sampler for the robot, not for the scenario: trained on a mix of the paper's
# five scenarios (each training problem's seed picks its scenario), tested on every
# scenario's own test environments by examples/bench/generalization.yaml.
# Train: refinery train examples/pick_place/mix_learned.yaml --out examples/pick_place/weights/mix.yaml
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: [1, 2, 3, 4, 5]}
seed: 1
plugins:
  task_planner: {plugin: ff}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 100000, time_limit: 2.0}
  collision_world: {plugin: bullet, padding: 0.004}
  samplers:
    # the features of every scenarioN_learned.yaml, so that these weights load there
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
# About as many resamples as scenarios 1-5 train with together (4 x 320 + 6000), in
# episodes of scenario 5's length, with its step size and the reward baseline.
training: {problems: 100, samples_per_problem: 64, episode_length: 16, step_size: 0.01, reward_baseline: true}
weights: weights/mix.yaml
