robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place}
problem: {scene: joint_out_of_limits.yaml, object: can1, region: target}
