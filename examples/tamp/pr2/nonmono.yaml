# The real PR2: non-monotonic (scenes/nonmono.yaml; Lagriffoul et al. 2018, problem 4): the three green sticks
# to table2, each onto the spot behind a blue stick, while every red and blue stick ends on
# its own start spot: those in front of a green stick or its goal must be moved away and
# put back.
# Same scene as examples/tamp/nonmono.yaml (pr2_lite); base poses reach further.
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, posture_retries: 5, cartesian_step: 0.02, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over a table from about 0.8 m
problem:
  scene: ../scenes/nonmono.yaml
  goal:
    - {object: green1, region: green1_goal}
    - {object: green2, region: green2_goal}
    - {object: green3, region: green3_goal}
    - {object: red1, region: red1_home}
    - {object: red2, region: red2_home}
    - {object: red3, region: red3_home}
    - {object: red4, region: red4_home}
    - {object: blue1, region: blue1_home}
    - {object: blue2, region: blue2_home}
    - {object: blue3, region: blue3_home}
    - {object: blue4, region: blue4_home}
  # stash_regions: default, every region no goal names (the stash spots behind the walls)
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
