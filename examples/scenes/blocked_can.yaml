# A can (can1) whose every reachable grasp is blocked: a movable can (can2) stands in front
# of it, fixed posts at its sides. The robot must move can2 to the stash square first.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.86, 0.10]
  - name: can2
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.735, 0.10]
obstacles:
  - name: post_left
    shape: {type: cylinder, radius: 0.015, height: 0.35}
    on: table
    position: [0.86, 0.205]
  - name: post_right
    shape: {type: cylinder, radius: 0.015, height: 0.35}
    on: table
    position: [0.86, -0.005]
  - name: post_back
    shape: {type: cylinder, radius: 0.015, height: 0.35}
    on: table
    position: [0.965, 0.10]
regions:
  - name: target
    on: table
    position: [0.80, -0.24]
    size: [0.12, 0.12]
  - name: stash1
    on: table
    position: [0.76, 0.44]
    size: [0.12, 0.12]
    color: [0.2, 0.4, 1.0, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
