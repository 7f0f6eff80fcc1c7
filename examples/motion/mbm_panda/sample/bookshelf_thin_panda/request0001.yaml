workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.876050380636148
      - joint_name: panda_joint2
        position: 1.08259059555153
      - joint_name: panda_joint3
        position: -0.7252369320967396
      - joint_name: panda_joint4
        position: -2.222271907174576
      - joint_name: panda_joint5
        position: -2.875483399624016
      - joint_name: panda_joint6
        position: 1.724932084474935
      - joint_name: panda_joint7
        position: 1.390785275564202
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0