# Swap two cans through a stash: can1 stands on spot_a and must go to spot_b, can2 stands on
# spot_b and must go to spot_a (goal in the run config). A putdown needs a free region, so one
# can has to wait on the stash spot first (a non-monotonic plan of three placements).
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.04, height: 0.2}
    on: table
    position: [0.8, 0.15]
  - name: can2
    shape: {type: cylinder, radius: 0.04, height: 0.2}
    on: table
    position: [0.8, -0.15]
regions:
  - name: spot_a
    on: table
    position: [0.8, 0.15]
    size: [0.12, 0.12]
    color: [0.9, 0.3, 0.2, 1.0]
  - name: spot_b
    on: table
    position: [0.8, -0.15]
    size: [0.12, 0.12]
    color: [0.2, 0.6, 0.9, 1.0]
  - name: stash
    on: table
    position: [0.8, 0.45]
    size: [0.12, 0.12]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
