# The real PR2: swap two cans (scenes/swap.yaml): can1 from spot_a to spot_b and can2 from spot_b to
# spot_a, one of them through the free stash spot.
# Same scene as examples/tamp/swap.yaml (pr2_lite); base poses reach further.
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, posture_retries: 5, cartesian_step: 0.02, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over a table from about 0.8 m
problem:
  scene: ../scenes/swap.yaml
  goal:
    - {object: can1, region: spot_b}
    - {object: can2, region: spot_a}
  stash_regions: [stash]
seed: 1
plugins:
  task_planner: {plugin: ff, time_limit: 3}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 20000, time_limit: 2.0}
  collision_world: {plugin: fcl, padding: 0.004}  # as examples/pick_place/pr2/ (docs/collision.md)
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline, base_distance: 0.7, base_headings: 8}  # eight spots 0.7 m away: the real PR2 reaches from there (pr2_lite: the square at 0.5 m)
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
