# The real PR2: set a table 2 m away (scenes/set_table_far.yaml): six objects onto their six mats; the
# robot starts out of reach and drives to the table.
# Same scene as examples/tamp/set_table_far.yaml (pr2_lite); base poses reach further.
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, posture_retries: 5, cartesian_step: 0.02, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over a table from about 0.8 m
problem:
  scene: ../scenes/set_table_far.yaml
  goal:
    - {object: cup, region: cup_mat}
    - {object: bowl, region: bowl_mat}
    - {object: jar, region: jar_mat}
    - {object: glass, region: glass_mat}
    - {object: mug, region: mug_mat}
    - {object: bottle, region: bottle_mat}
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
