# Setting a table: three objects (a cup, a bowl and a jar) stand in a row at the back of the
# paper's table; each comes forward onto its own place mat. A goal of three
# placements (examples/pick_place/set_table.yaml); no base motion is needed, as the arms
# reach everything from the start.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: cup
    shape: {type: cylinder, radius: 0.04, height: 0.2}
    on: table
    position: [0.94, 0.22]
  - name: bowl
    shape: {type: cylinder, radius: 0.05, height: 0.2}
    on: table
    position: [0.94, 0.0]
  - name: jar
    shape: {type: cylinder, radius: 0.045, height: 0.22}
    on: table
    position: [0.94, -0.22]
regions:
  - name: cup_mat
    on: table
    position: [0.80, 0.33]
    size: [0.12, 0.12]
    color: [0.9, 0.3, 0.2, 1]
  - name: bowl_mat
    on: table
    position: [0.80, 0.11]
    size: [0.12, 0.12]
    color: [0.2, 0.6, 0.9, 1]
  - name: jar_mat
    on: table
    position: [0.80, -0.11]
    size: [0.12, 0.12]
    color: [0.3, 0.8, 0.3, 1]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
