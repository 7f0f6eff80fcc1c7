max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.145672205036801
      - position: 1.405580851663902
        joint_name: panda_joint2
      - position: -0.7186595021584204
        joint_name: panda_joint3
      - position: -1.286335506847694
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 1.860754618558627
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 1.593545226530001
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""