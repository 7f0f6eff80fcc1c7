# can1 stands among four fixed posts 9 cm from it, 10 cm tall (can1 is 12 cm):
# no side grasp fits between them, a grasp from above does (tests/pick_place/cli_run_test.cpp).
tables:
  - name: table
    position: [0.6, 0.0]
    top: [0.6, 1.0]
    thickness: 0.1
    height: 0.2
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.03, height: 0.12}
    on: table
    position: [0.55, 0.1]
obstacles:
  - {name: post_n, shape: {type: box, size: [0.03, 0.03, 0.10]}, on: table, position: [0.55, 0.19]}
  - {name: post_s, shape: {type: box, size: [0.03, 0.03, 0.10]}, on: table, position: [0.55, 0.01]}
  - {name: post_e, shape: {type: box, size: [0.03, 0.03, 0.10]}, on: table, position: [0.64, 0.1]}
  - {name: post_w, shape: {type: box, size: [0.03, 0.03, 0.10]}, on: table, position: [0.46, 0.1]}
regions:
  - name: target
    on: table
    position: [0.5, -0.25]
    size: [0.12, 0.12]
robot:
  group_states: {arm: ready, hand: open}
