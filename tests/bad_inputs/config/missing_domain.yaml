robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/no_such_domain.pddl
problem: {scenario: paper, number: 1}
