# Three blocks at the Franka Panda's low table, for the stack domain (examples/stack/
# panda_tower.yaml): red on green on blue. A spare spot takes a block in the way.
# Format: docs/scenes.md.
tables:
  - name: table
    position: [0.6, 0.0]
    top: [0.6, 1.0]
    thickness: 0.1
    height: 0.2                  # top surface at z = 0.3
objects:
  - name: red
    shape: {type: cylinder, radius: 0.025, height: 0.08}
    on: table
    position: [0.45, 0.2]
  - name: green
    shape: {type: cylinder, radius: 0.025, height: 0.08}
    on: table
    position: [0.55, 0.0]
  - name: blue
    shape: {type: cylinder, radius: 0.025, height: 0.08}
    on: table
    position: [0.45, -0.2]
regions:
  - name: spare1
    on: table
    position: [0.65, 0.3]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0]
robot:
  group_states: {arm: ready, hand: open}
