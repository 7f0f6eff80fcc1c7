robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 1}
