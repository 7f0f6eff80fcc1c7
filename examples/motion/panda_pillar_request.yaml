# A MoveIt MotionPlanRequest (moveit_msgs/MotionPlanRequest as YAML): MoveIt's Panda group
# is panda_arm (map it to this SRDF's `arm` with --group arm); from the "ready" pose turned
# to the right to the same pose turned to the left, with the pillar of
# panda_pillar_scene.yaml in between.
group_name: panda_arm
planner_id: RRTConnect
allowed_planning_time: 5.0
num_planning_attempts: 1
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [-0.8, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
  is_diff: false
goal_constraints:
  - name: ''
    joint_constraints:
      - {joint_name: panda_joint1, position: 0.8, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint2, position: -0.785, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint3, position: 0.0, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint4, position: -2.356, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint5, position: 0.0, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint6, position: 1.571, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
      - {joint_name: panda_joint7, position: 0.785, tolerance_above: 0.001, tolerance_below: 0.001, weight: 1.0}
    position_constraints: []
    orientation_constraints: []
    visibility_constraints: []
path_constraints: {name: '', joint_constraints: [], position_constraints: [], orientation_constraints: [], visibility_constraints: []}
trajectory_constraints: {constraints: []}
