# The paper's table and can in a room whose four fixed walls meet at their corners (and
# touch the table's far edge): the walls touching each other and the table are the scene,
# not a start collision (tests/pick_place/cli_run_test.cpp).
tables:
  - {name: table, position: [1.0, 0.0], top: [0.65, 1.5], thickness: 0.2, height: 0.6}
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.78, 0.05]
obstacles:
  - {name: wall_n, shape: {type: box, size: [0.1, 3.0, 1.5]}, position: [1.375, 0.0, 0.75]}
  - {name: wall_s, shape: {type: box, size: [0.1, 3.0, 1.5]}, position: [-1.05, 0.0, 0.75]}
  - {name: wall_e, shape: {type: box, size: [2.525, 0.1, 1.5]}, position: [0.1625, -1.45, 0.75]}
  - {name: wall_w, shape: {type: box, size: [2.525, 0.1, 1.5]}, position: [0.1625, 1.45, 0.75]}
regions:
  - {name: target, on: table, position: [0.80, -0.24], size: [0.12, 0.12]}
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
