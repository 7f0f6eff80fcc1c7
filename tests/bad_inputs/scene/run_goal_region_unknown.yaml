robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scene: goal_region_unknown.yaml, object: can1, region: nowhere}
