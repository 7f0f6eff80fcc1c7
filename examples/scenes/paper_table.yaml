# The tabletop of the paper's experiments (Chitnis et al.): a 0.65 x 1.5 m table top, 0.2 m
# thick, on 0.6 m legs; the target can (r = 0.05 m, h = 0.25 m) with two cans obstructing
# it from the robot's side; a red putdown square; the PR2 1 m from the table centre with
# its torso lifted 0.3 m. Format: core/include/refinery/scene.h.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [1.05, 0.0]
  - name: obstruction1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.9, 0.06]
  - name: obstruction2
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.9, -0.07]
regions:
  - name: putdown
    on: table
    position: [0.95, -0.5]
    size: [0.15, 0.15]
    color: [1, 0, 0, 1]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
