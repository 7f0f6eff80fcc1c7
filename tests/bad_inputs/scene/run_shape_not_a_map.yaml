robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: shape_not_a_map.yaml, object: can1, region: target}
