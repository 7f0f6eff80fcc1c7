# A mug on one table and its goal region on a second table 1.6 m further along: from where
# the robot starts it reaches the mug but not the goal, so the run moves the base (decided
# from the robot's base group and what the arms reach, not by a flag).
tables:
  - name: counter
    position: [1.0, 0.0]
    top: [0.65, 1.0]
    thickness: 0.2
    height: 0.6
  - name: shelf_table
    position: [1.0, 1.6]
    top: [0.65, 0.8]
    thickness: 0.2
    height: 0.6
objects:
  - name: mug
    shape: {type: cylinder, radius: 0.045, height: 0.14}
    on: counter
    position: [0.76, 0.05]
regions:
  - name: shelf_spot
    on: shelf_table
    position: [0.8, 1.6]
    size: [0.14, 0.14]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
