# The real PR2: tower of Hanoi, 5 discs (scenes/hanoi_5.yaml): 31 moves at the least.
# Same scene as examples/tamp/hanoi_5.yaml (pr2_lite); base poses reach further.
robot: ../../models/pr2/pr2.urdf  # the real PR2, meshes as convex hulls; pr2.srdf beside it
domain: {plugin: stack, posture_retries: 5, cartesian_step: 0.02, base_square: 1.8}  # base poses up to 0.9 m from a target: the real PR2 reaches over a table from about 0.8 m
problem: {scene: ../scenes/hanoi_5.yaml, tower: [d1, d2, d3, d4, d5], region: peg3}  # top first
seed: 1
plugins:
  task_planner: {plugin: ff, time_limit: 3}
  motion_planner: {plugin: ompl, planner: RRTConnect, max_checks: 20000, time_limit: 2.0}
  collision_world: {plugin: fcl, padding: 0.004}  # as examples/pick_place/pr2/ (docs/collision.md)
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline, base_distance: 0.6}  # the square's corners 0.85 m away: the real PR2 reaches over a tower from nearer than over a table (pr2_lite: 0.5 m)
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
