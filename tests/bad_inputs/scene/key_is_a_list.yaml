# Found by fuzz_scene: a list used as a mapping key (YAML allows it) escaped as yaml-cpp's
# "bad conversion", an internal error of the CLI.
tables:
  - {name: table, position: [1.0, 0.0], top: [0.65, 1.5], [0.8, -0.3], size: [0.12, 0.12]}
objects:
  - name: can1
    shape: {type: cylinder, radius: 0.05, height: 0.25}
    on: table
    position: [0.85, 0.0]
regions:
  - {name: target, on: table, position: [0.8, -0.3], size: [0.12, 0.12]}
