# Non-monotonic (scenes/nonmono.yaml; Lagriffoul et al. 2018, problem 4): the three green sticks
# to table2, each onto the spot behind a blue stick, while every red and blue stick ends on
# its own start spot: those in front of a green stick or its goal must be moved away and
# put back.
# Hand-coded samplers, randomized refinement.
robot: ../models/pr2_lite/pr2_lite.urdf
domain: {plugin: pick_place, posture_retries: 5, cartesian_step: 0.02}
problem:
  scene: scenes/nonmono.yaml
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
  # The arms, and what they hold, keep 2 mm from each other (docs/collision.md): without it
  # two arms passing close between two checked states grazed in FCL's re-check.
  collision_world: {plugin: bullet, padding: 0.004, self_padding: 0.002,
                    self_padding_groups: [left_arm, right_arm]}
  samplers:
    grasp_pose: {plugin: baseline}
    putdown_pose: {plugin: baseline}
    base_pose: {plugin: baseline}
refinement: {algorithm: randomized, max_iterations: 100, max_replans: 200, time_limit: 60}
