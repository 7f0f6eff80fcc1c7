# The clutter ladder, 1 object (wbthomason-robotics/planet clutter/clutter_1.xml, built on
# Lagriffoul et al.'s clutter benchmark): the layout of examples/tamp/scenes/clutter.yaml with
# no red sticks and only the first 1 of planet's blue/green sticks (blue1).
# Goal (in the run config): each blue stick onto its spot on table3, each green one onto its
# spot on table4. Unused spots and the stash rows are spare regions.
tables:
  # source table ahead (the benchmark's 1.5 x 0.7 m tables, here 1.8 x 0.72)
  - name: table1
    position: [2.2, 0.0]
    top: [0.72, 1.8]
    thickness: 0.2
    height: 0.6
  # source table behind
  - name: table2
    position: [-2.2, 0.0]
    top: [0.72, 1.8]
    thickness: 0.2
    height: 0.6
  # blue sticks go here (left)
  - name: table3
    position: [0.0, 2.2]
    top: [1.8, 0.72]
    thickness: 0.2
    height: 0.6
  # green sticks go here (right)
  - name: table4
    position: [0.0, -2.2]
    top: [1.8, 0.72]
    thickness: 0.2
    height: 0.6
objects:
  - name: blue1
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.14, 0.675]
regions:
  - name: blue_spot1
    on: table3
    position: [-0.6, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot2
    on: table3
    position: [-0.4, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot3
    on: table3
    position: [-0.2, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot4
    on: table3
    position: [0.0, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot5
    on: table3
    position: [0.2, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot6
    on: table3
    position: [0.4, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue_spot7
    on: table3
    position: [0.6, 1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: green_spot1
    on: table4
    position: [-0.6, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot2
    on: table4
    position: [-0.4, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot3
    on: table4
    position: [-0.2, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot4
    on: table4
    position: [0.0, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot5
    on: table4
    position: [0.2, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot6
    on: table4
    position: [0.4, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green_spot7
    on: table4
    position: [0.6, -1.96]
    size: [0.1, 0.1]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: stash3_1
    on: table3
    position: [-0.6, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_2
    on: table3
    position: [-0.4, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_3
    on: table3
    position: [-0.2, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_4
    on: table3
    position: [0.0, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_5
    on: table3
    position: [0.2, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_6
    on: table3
    position: [0.4, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash3_7
    on: table3
    position: [0.6, 2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_1
    on: table4
    position: [-0.6, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_2
    on: table4
    position: [-0.4, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_3
    on: table4
    position: [-0.2, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_4
    on: table4
    position: [0.0, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_5
    on: table4
    position: [0.2, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_6
    on: table4
    position: [0.4, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash4_7
    on: table4
    position: [0.6, -2.44]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
