# The Sussman anomaly for the stack domain: C on A, A and B on the table; goal (in the run
# config) A on B on C. Undoing C first is required, and stacking A on B first (the greedy
# subgoal) has to be undone. Blocks of 0.06 x 0.06 x 0.10 m like examples/tamp/scenes/blocks_*.yaml; two
# spare spots take a cube that is in the way.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: A
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    on: table
    position: [0.8, 0.12]
  - name: C  # on A
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    position: [0.8, 0.12, 0.950]
  - name: B
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    on: table
    position: [0.8, -0.16]
regions:
  - name: spare1
    on: table
    position: [0.8, 0.4]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: spare2
    on: table
    position: [0.8, -0.42]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
