robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 4}
plugins:
  samplers:
    putdown_pose:
      plugin: learned
      features: [target_distance, {obstruction_distance: {fixed: maybe}}]
