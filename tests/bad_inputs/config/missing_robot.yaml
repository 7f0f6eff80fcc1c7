robot: ../../../examples/models/pr2_lite/no_such_robot.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scenario: paper, number: 1}
