robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: ../../../examples/scenes/blocked_can.yaml, object: can1, region: target, base_motion: true}
