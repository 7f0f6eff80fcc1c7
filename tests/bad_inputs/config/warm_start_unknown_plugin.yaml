robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 1}
plugins:
  samplers:
    grasp_pose: {plugin: learned}
    putdown_pose: {plugin: learned}
    base_pose: {plugin: baseline}
training:
  warm_start:
    sampler: {plugin: hand_made}
