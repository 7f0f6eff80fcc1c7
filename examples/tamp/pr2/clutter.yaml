# The real PR2: clutter (scenes/clutter.yaml; Lagriffoul et al. 2018, problem 3): 7 blue sticks onto table3
# and 7 green ones onto table4, from two tables cluttered with 14 red sticks that are in the
# way; a red stick that blocks a grasp goes to a stash spot (every region no goal names).
# Same scene as examples/tamp/clutter.yaml (pr2_lite); base poses reach further.
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: pick_place, posture_retries: 5, cartesian_step: 0.02, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over a table from about 0.8 m
problem:
  scene: ../scenes/clutter.yaml
  goal:
    - {object: blue1, region: blue_spot1}
    - {object: blue2, region: blue_spot2}
    - {object: blue3, region: blue_spot3}
    - {object: blue4, region: blue_spot4}
    - {object: blue5, region: blue_spot5}
    - {object: blue6, region: blue_spot6}
    - {object: blue7, region: blue_spot7}
    - {object: green1, region: green_spot1}
    - {object: green2, region: green_spot2}
    - {object: green3, region: green_spot3}
    - {object: green4, region: green_spot4}
    - {object: green5, region: green_spot5}
    - {object: green6, region: green_spot6}
    - {object: green7, region: green_spot7}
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
