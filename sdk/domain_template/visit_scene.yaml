# Two spots on the paper's table for the visit domain to touch (visit.yaml.in).
tables:
  - {name: table, position: [1.0, 0.0], top: [0.65, 1.5], thickness: 0.2, height: 0.6}
regions:
  - {name: near_spot, on: table, position: [0.75, 0.15], size: [0.1, 0.1], color: [0.2, 0.6, 0.9, 1]}
  - {name: far_spot, on: table, position: [0.85, 0.35], size: [0.1, 0.1], color: [0.9, 0.5, 0.1, 1]}
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
