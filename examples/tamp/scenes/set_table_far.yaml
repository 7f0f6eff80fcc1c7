# Set a table 2 m away: six objects stand in a row at the back of a table whose near edge is
# 2 m ahead of the robot, and each comes forward onto its own place mat at the front. Nothing
# is in reach from the start: the robot has to drive to the table first (the domain decides
# that from what the arms reach, not a flag). Goal of six placements in the run config.
tables:
  - name: table
    position: [2.325, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: cup
    shape: {type: cylinder, radius: 0.04, height: 0.2}
    on: table
    position: [2.22, 0.55]
  - name: bowl
    shape: {type: cylinder, radius: 0.05, height: 0.2}
    on: table
    position: [2.22, 0.33]
  - name: jar
    shape: {type: cylinder, radius: 0.045, height: 0.22}
    on: table
    position: [2.22, 0.11]
  - name: glass
    shape: {type: cylinder, radius: 0.035, height: 0.18}
    on: table
    position: [2.22, -0.11]
  - name: mug
    shape: {type: cylinder, radius: 0.045, height: 0.14}
    on: table
    position: [2.22, -0.33]
  - name: bottle
    shape: {type: cylinder, radius: 0.035, height: 0.25}
    on: table
    position: [2.22, -0.55]
regions:
  - name: cup_mat
    on: table
    position: [2.11, 0.55]
    size: [0.12, 0.12]
    color: [0.9, 0.3, 0.2, 1.0]
  - name: bowl_mat
    on: table
    position: [2.11, 0.33]
    size: [0.12, 0.12]
    color: [0.2, 0.6, 0.9, 1.0]
  - name: jar_mat
    on: table
    position: [2.11, 0.11]
    size: [0.12, 0.12]
    color: [0.3, 0.8, 0.3, 1.0]
  - name: glass_mat
    on: table
    position: [2.11, -0.11]
    size: [0.12, 0.12]
    color: [0.9, 0.8, 0.2, 1.0]
  - name: mug_mat
    on: table
    position: [2.11, -0.33]
    size: [0.12, 0.12]
    color: [0.7, 0.3, 0.8, 1.0]
  - name: bottle_mat
    on: table
    position: [2.11, -0.55]
    size: [0.12, 0.12]
    color: [0.3, 0.8, 0.8, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
