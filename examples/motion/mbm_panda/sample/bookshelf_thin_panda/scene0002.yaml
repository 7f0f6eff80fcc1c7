name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.2623204016845199, 0.9784505677618778, -0.26]
          orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
    - primitive_poses:
        - orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
          position: [-0.1669226161241344, 0.777813958925971, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
          position: [-0.04325429325822505, 0.7464502822218581, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
          position: [0.6648528023500161, 0.8763638265105068, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
          position: [0.6010079083432425, 0.5830581464231227, -0.01000000000000001]
    - primitive_poses:
        - position: [-0.07998622918441482, 1.065263376858417, 0.24]
          orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.109771900893798, 0.7633198951725828, 0.24]
          orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - position: [0.5853617741950413, 0.8965236447255029, 0.49]
          orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
    - primitive_poses:
        - position: [0.5483520860705209, 0.5964122548001041, 0.49]
          orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6140729833862225, 0.7892492452167085]
          position: [0.03428742381893617, 1.036282294027035, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8607349987998014, 1.033017541665914, 0.12]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
          position: [-0.1085782784912956, 1.278846283816202, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
          position: [0.7132377535096285, 0.4514295752912557, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
          position: [-0.2560755237814685, 0.6972583174415439, 0.12]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: shelf_bottom
      primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, -0.35]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, 0.15]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, -0.09999999999999998]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, 0.4000000000000001]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
      id: shelf_middle_top
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
          position: [0.3023297375091665, 0.8651379295537288, 0.6500000000000001]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, 0.9000000000000001]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
      id: shelf_top_top
    - primitive_poses:
        - position: [0.3023297375091665, 0.8651379295537288, 0.2000000000000001]
          orientation: [0, 0, 0.6140729833862224, 0.7892492452167086]
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert