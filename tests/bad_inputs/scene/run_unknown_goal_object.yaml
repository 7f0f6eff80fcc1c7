robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: unknown_goal_object.yaml, object: ghost_can, region: target}
