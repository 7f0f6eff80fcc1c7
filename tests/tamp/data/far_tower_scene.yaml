# Three blocks on a table the robot cannot reach from where it starts, none of them in a
# region: the tower [red, green, blue] stands on blue where blue stands, so it is reached
# as blue is, from a base pose by the table (stack.pddl's `above` with an object).
tables:
  - name: table
    position: [2.4, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: red
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [2.14, 0.26]
  - name: green
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [2.22, 0.06]
  - name: blue
    shape: {type: cylinder, radius: 0.04, height: 0.15}
    on: table
    position: [2.14, -0.12]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
