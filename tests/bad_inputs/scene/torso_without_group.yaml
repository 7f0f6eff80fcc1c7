tables:
  - {name: table, position: [0.6, 0.0], top: [0.65, 1.5], thickness: 0.2, height: 0.6}
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.03, height: 0.12}
    on: table
    position: [0.5, 0.0]
regions:
  - {name: target, on: table, position: [0.5, -0.3], size: [0.12, 0.12]}
robot:
  torso: 0.3
