robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scene: on_unknown_table.yaml, object: can1, region: target}
