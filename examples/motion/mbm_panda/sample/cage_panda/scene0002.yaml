robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.825255718958734, 0.008276496717869383, 0.3114836499005267]
          orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.825255718958734, 0.008276496717869383, 0.2314836499005266]
          orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
          position: [1.172668842855128, 0.05075144632995188, 0.5914836499005267]
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
          position: [0.8748861652296474, 0.01434434666245259, 0.9414836499005266]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - position: [0.4778425950623401, -0.03419845289421314, 0.3914836499005266]
          orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.4778425950623401, -0.03419845289421314, 0.6914836499005266]
          orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8677306685708164, -0.3391366271785244, 0.5914836499005267]
          orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.06079093099193361, 0.9981505210684077]
          position: [0.7827807693466513, 0.3556896206142632, 0.5914836499005267]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_model_name: panda
allowed_collision_matrix:
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]