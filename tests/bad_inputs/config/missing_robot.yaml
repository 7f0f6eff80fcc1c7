robot: ../../../examples/models/pr2_lite/no_such_robot.urdf
domain: {plugin: pick_place}
problem: {scenario: paper, number: 1}
