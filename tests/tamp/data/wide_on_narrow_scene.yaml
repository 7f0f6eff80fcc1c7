# Two cylinders of different widths on the paper's table (tests/tamp/data/wide_on_narrow.yaml).
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: Big
    shape: {type: cylinder, radius: 0.05, height: 0.12}
    on: table
    position: [0.78, 0.15]
  - name: Small
    shape: {type: cylinder, radius: 0.03, height: 0.12}
    on: table
    position: [0.78, -0.15]
regions:
  - name: spare
    on: table
    position: [0.8, 0.42]
    size: [0.12, 0.12]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
