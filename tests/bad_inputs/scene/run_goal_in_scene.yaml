robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: goal_in_scene.yaml, object: can1, region: target}
