# A can walled in on the table by four tall fixed walls that meet at their corners: no arm
# reaches it from the start or from any base pose near it (tests/pick_place/cli_run_test.cpp).
# The walls touching each other are the scene, not a collision.
tables:
  - {name: table, position: [1.0, 0.0], top: [0.65, 1.5], thickness: 0.2, height: 0.6}
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [1.0, 0.0]
obstacles:
  - {name: wall_n, shape: {type: box, size: [0.02, 0.30, 1.2]}, on: table, position: [1.14, 0.0]}
  - {name: wall_s, shape: {type: box, size: [0.02, 0.30, 1.2]}, on: table, position: [0.86, 0.0]}
  - {name: wall_e, shape: {type: box, size: [0.30, 0.02, 1.2]}, on: table, position: [1.0, -0.14]}
  - {name: wall_w, shape: {type: box, size: [0.30, 0.02, 1.2]}, on: table, position: [1.0, 0.14]}
regions:
  - {name: target, on: table, position: [0.80, -0.40], size: [0.12, 0.12]}
robot:
  base: [-0.6, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
