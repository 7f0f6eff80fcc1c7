# Clutter (Lagriffoul et al. 2018, problem 3; geometry from
# problems/tmp-benchmark-data/problem3/clutter.xml of caelan/pybullet-planning, with the two
# duplicated red poses as fixed in wbthomason-robotics/planet clutter/clutter.xml). Four
# tables around the robot, 2.2 m away; 28 sticks (0.04 x 0.04 x 0.2 m boxes) stand on the
# tables ahead (table1) and behind (table2): 7 blue, 7 green and 14 red. Goal (in the run
# config): every blue stick onto its spot on table3 (left), every green one onto table4
# (right); the red ones are only in the way and go to the stash spots (the far rows of
# tables 3 and 4) when they block a grasp. The benchmark's 0.1 m grid of stick positions is
# stretched 1.2x in depth and 1.5x along the table (0.12 m and 0.15 m), and the tables to
# 0.72 x 1.8 m, so that a PR2 hand fits between sticks; no arena walls, so the robot may
# reach the far rows from the tables' far sides. See examples/tamp/PROVENANCE.md.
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
  - name: blue2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.38, 0.075]
  - name: blue3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.02, -0.225]
  - name: blue4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-1.9, 0.675]
  - name: blue5
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.38, 0.525]
  - name: blue6
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.38, -0.675]
  - name: blue7
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.26, 0.375]
  - name: green1
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.26, -0.525]
  - name: green2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.9, -0.675]
  - name: green3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.02, 0.075]
  - name: green4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.14, -0.375]
  - name: green5
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.14, 0.375]
  - name: green6
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-1.9, 0.375]
  - name: green7
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.14, -0.375]
  - name: red1
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.02, 0.825]
  - name: red2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.38, -0.825]
  - name: red3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.02, 0.525]
  - name: red4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.26, 0.375]
  - name: red5
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.02, -0.525]
  - name: red6
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.9, -0.525]
  - name: red7
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.5, -0.075]
  - name: red8
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.02, 0.825]
  - name: red9
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.02, 0.075]
  - name: red10
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.9, 0.225]
  - name: red11
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.02, 0.525]
  - name: red12
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.14, -0.675]
  - name: red13
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.02, -0.225]
  - name: red14
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [-2.38, 0.675]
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
