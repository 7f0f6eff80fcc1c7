# Three blocks on the paper's table, for the stack domain: stack them into one tower, red on
# green on blue (examples/stack/three_blocks.yaml). Two spare spots on the left take a
# block that is in the way.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: red
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [0.74, 0.26]
  - name: green
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [0.82, 0.06]
  - name: blue
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [0.74, -0.12]
regions:
  - name: spare1
    on: table
    position: [0.76, 0.46]
    size: [0.12, 0.12]
    color: [0.2, 0.4, 1.0, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
