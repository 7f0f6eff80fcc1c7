robot: ../../../examples/models/pr2_lite/pr2_lite.urdf
domain: ../../../examples/domains/pick_place.pddl
problem: {scene: unknown_goal_object.yaml, object: ghost_can, region: target}
