robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 1}
plugins:
  samplers:
    grasp_pose: {plugin: learned, features: [target_distance, height]}
    putdown_pose: {plugin: learned, features: [target_distance, height]}
    base_pose: {plugin: baseline}
training: {problems: 2, samples_per_problem: 4, episode_length: 2}
refinement: {return_rule: learned}
