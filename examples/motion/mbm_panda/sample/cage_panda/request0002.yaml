goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.02787885714439522
      - joint_name: panda_joint2
        position: 0.5267589407906783
      - position: 0.01754418056932318
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.610230636529973
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.561561497763467
      - joint_name: panda_joint7
        position: -2.163739642506961
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
allowed_planning_time: 60
max_velocity_scaling_factor: 0