format: refinery-weights
version: 1
config: learned.yaml
seed: 1
training: {problems: 2, samples_per_problem: 4, episode_length: 2, step_size: 0.050000000000000003, reward_baseline: false, rewards: {ik_infeasible: -1, ik_feasible: 3, motion_failure: -3, motion_success: 5}}
samplers:
  grasp_pose:
    features: [target_distance, height]
    theta:
      grasp_pose_left: [0.15691518757060224, 0.51245391495410031]
  putdown_pose:
    features: [target_distance, height]
    theta:
      putdown_pose_left: [-0.039777574192865477, 0.15453631927730926]
refinement_rules:
  stall_patience: 3
  refinements: 12
  patience_costs: {0: 9.5, 3: 6.25}
  resample:
    motion_failure/grasp_pose_left/own: [4, 7]
