robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place, base_square: -1.0}
problem: {scenario: paper, number: 5}
