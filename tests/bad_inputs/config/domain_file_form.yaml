robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scenario: paper, number: 1}
