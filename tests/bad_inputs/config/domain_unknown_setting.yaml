robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place, pdl: other.pddl}
problem: {scenario: paper, number: 1}
