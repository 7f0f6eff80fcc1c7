tables:
  - {name: table, position: [1.0, 0.0], top: [0.65, 1.5], thickness: 0.2, height: 0.6}
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.85, 0.0]
regions:
  - {name: target, on: table, position: [0.8, -0.3], size: [0.12, 0.12]}
tower: [can1]
robot:
  joints: {l_elbow_flex_joint: -1.0}
