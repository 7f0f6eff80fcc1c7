# Non-monotonic (Lagriffoul et al. 2018, problem 4; geometry from
# problems/tmp-benchmark-data/problem4/nonmono.xml of caelan/pybullet-planning, rebuilt for
# pr2_lite). Two tables, each split in half by a low wall (a fixed 0.05 x 0.2 m board). On
# table1 (ahead) each of three green sticks stands between a red stick in front of it and the
# wall behind it; the greens go to table2 (right), onto spots each right behind a blue stick,
# again with the wall behind. The goal (in the run config) keeps every red and blue stick on
# its own home spot: to reach a green stick or its goal spot the robot must move the red or
# blue one in front of it away and then put it back. Sticks are 0.04 x 0.04 x 0.2 m boxes;
# front and back rows are 0.15 m apart (the benchmark's 0.06 m leaves no room for a PR2 hand),
# the walls 0.1 m behind the back row. Stash spots lie behind the walls, reached from the
# tables' far sides.
tables:
  # the benchmark's table1: 1.5 x 0.7 m, long side facing the robot
  - name: table1
    position: [2.2, 0.0]
    top: [0.7, 1.5]
    thickness: 0.2
    height: 0.6
  # the benchmark's table2
  - name: table2
    position: [1.0, -2.1]
    top: [1.5, 0.7]
    thickness: 0.2
    height: 0.6
objects:
  - name: red1
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.95, 0.4]
  - name: red2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.95, 0.1]
  - name: red3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.95, -0.2]
  - name: red4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [1.95, -0.5]
  - name: green1  # behind red2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.1, 0.1]
  - name: green2  # behind red3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.1, -0.2]
  - name: green3  # behind red4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table1
    position: [2.1, -0.5]
  - name: blue1
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [1.4, -1.85]
  - name: blue2
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [1.1, -1.85]
  - name: blue3
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [0.8, -1.85]
  - name: blue4
    shape: {type: box, size: [0.04, 0.04, 0.2]}
    on: table2
    position: [0.5, -1.85]
obstacles:
  - name: split1  # the wall along table1's middle
    shape: {type: box, size: [0.05, 1.5, 0.2]}
    on: table1
    position: [2.2, 0.0]
  - name: split2  # the wall along table2's middle
    shape: {type: box, size: [1.5, 0.05, 0.2]}
    on: table2
    position: [1.0, -2.1]
regions:
  - name: red1_home
    on: table1
    position: [1.95, 0.4]
    size: [0.08, 0.08]
    color: [1.0, 0.2, 0.2, 1.0]
  - name: red2_home
    on: table1
    position: [1.95, 0.1]
    size: [0.08, 0.08]
    color: [1.0, 0.2, 0.2, 1.0]
  - name: red3_home
    on: table1
    position: [1.95, -0.2]
    size: [0.08, 0.08]
    color: [1.0, 0.2, 0.2, 1.0]
  - name: red4_home
    on: table1
    position: [1.95, -0.5]
    size: [0.08, 0.08]
    color: [1.0, 0.2, 0.2, 1.0]
  - name: blue1_home
    on: table2
    position: [1.4, -1.85]
    size: [0.08, 0.08]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue2_home
    on: table2
    position: [1.1, -1.85]
    size: [0.08, 0.08]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue3_home
    on: table2
    position: [0.8, -1.85]
    size: [0.08, 0.08]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: blue4_home
    on: table2
    position: [0.5, -1.85]
    size: [0.08, 0.08]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: green1_goal
    on: table2
    position: [1.1, -2.0]
    size: [0.08, 0.08]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green2_goal
    on: table2
    position: [0.8, -2.0]
    size: [0.08, 0.08]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: green3_goal
    on: table2
    position: [0.5, -2.0]
    size: [0.08, 0.08]
    color: [0.2, 0.8, 0.3, 1.0]
  - name: stash1_1
    on: table1
    position: [2.42, 0.4]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash1_2
    on: table1
    position: [2.42, 0.1]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash1_3
    on: table1
    position: [2.42, -0.2]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash1_4
    on: table1
    position: [2.42, -0.5]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash2_1
    on: table2
    position: [1.4, -2.32]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash2_2
    on: table2
    position: [1.1, -2.32]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash2_3
    on: table2
    position: [0.8, -2.32]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: stash2_4
    on: table2
    position: [0.5, -2.32]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
