# A Franka Panda (fixed base at the world origin) at a low table: can1 stands behind two
# obstructions, one between it and the robot and one beside it; the goal square is to the
# robot's right. Format: docs/scenes.md.
tables:
  - name: table
    position: [0.6, 0.0]
    top: [0.6, 1.0]
    thickness: 0.1
    height: 0.2                  # top surface at z = 0.3
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.03, height: 0.12}
    on: table
    position: [0.6, 0.15]
  - name: obstruction1
    shape: {type: cylinder, radius: 0.03, height: 0.2}
    on: table
    position: [0.48, 0.15]
  - name: obstruction2
    shape: {type: box, size: [0.06, 0.06, 0.2]}
    on: table
    position: [0.6, 0.27]
regions:
  - name: target
    on: table
    position: [0.5, -0.25]
    size: [0.12, 0.12]
    color: [0.85, 0.2, 0.2]
robot:
  group_states: {arm: ready, hand: open}
