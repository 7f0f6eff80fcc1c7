robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: kitchen}
problem: {scenario: paper, number: 1}
