# A MoveIt PlanningScene (moveit_msgs/PlanningScene as YAML, the form MotionBenchMaker
# writes): the Panda on a table top, a pillar in front of it between the start and the goal
# of panda_pillar_request.yaml, and a shelf board above. Frames: the table is given in the
# planning frame (panda_link0, the robot's root), the board through a fixed frame.
name: panda_pillar
robot_model_name: panda
fixed_frame_transforms:
  - header: {frame_id: panda_link0}
    child_frame_id: shelf
    transform:
      translation: [0.55, 0.0, 0.75]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [panda_finger_joint1]
    position: [0.04]
world:
  collision_objects:
    - header: {frame_id: panda_link0}
      id: table
      primitives:
        - type: box
          dimensions: [1.2, 1.4, 0.04]
      primitive_poses:
        - position: [0.3, 0, -0.025]
          orientation: [0, 0, 0, 1]
    - header: {frame_id: panda_link0}
      id: pillar
      primitives:
        - type: cylinder
          dimensions: [0.6, 0.04]   # height, radius
      primitive_poses:
        - position: {x: 0.36, y: 0.0, z: 0.3}
          orientation: {x: 0, y: 0, z: 0, w: 1}
    - header: {frame_id: shelf}
      id: board
      primitives:
        - type: 1                   # shape_msgs/SolidPrimitive BOX
          dimensions: [0.4, 0.8, 0.03]
      primitive_poses:
        - position: [0, 0, 0]
          orientation: [0, 0, 0, 1]
