robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scene: unknown_group_state.yaml, object: can1, region: target}
