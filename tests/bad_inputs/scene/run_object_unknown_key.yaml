robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: object_unknown_key.yaml, object: can1, region: target}
