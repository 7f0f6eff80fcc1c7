robot: ../../../examples/models/panda/panda.urdf
domain: {plugin: pick_place}
problem: {scene: torso_without_group.yaml, object: can1, region: target}
