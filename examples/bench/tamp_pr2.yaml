# The TAMP suite on the real PR2 (examples/models/pr2, checked with FCL): the problems of
# examples/tamp/pr2/, the same scenes as tamp.yaml's (examples/tamp/PROVENANCE.md, "Real PR2"),
# each a named scenario whose run config is examples/tamp/pr2/<name>.yaml, and tamp.yaml's
# protocol: 20 test environments (run seeds) per problem, B as the config is, U and L by
# `overrides:`. The overrides replace each sampler's whole mapping, so the baseline base
# sampler's settings (tuned to the real PR2: `base_distance`, `base_headings`) go with it.
#   refinery bench examples/bench/tamp_pr2.yaml --out /tmp/tamp_pr2 --jobs 2
seed: 1
scenarios: [hanoi_3, hanoi_4, hanoi_5, hanoi_6, blocks_03, blocks_05, blocks_08, blocks_10,
            clutter, nonmono, sussman, swap, set_table_far, clutter_ladder_01, clutter_ladder_02,
            clutter_ladder_04, clutter_ladder_06, clutter_ladder_08, clutter_ladder_10, clutter_ladder_12,
            clutter_ladder_14]
environments: 20
batch_size: 20
compare: [B, L]
systems:
  - {name: B, config: "../tamp/pr2/{N}.yaml"}
  - name: U
    config: "../tamp/pr2/{N}.yaml"
    overrides:
      plugins.samplers.grasp_pose: {plugin: uniform}
      plugins.samplers.putdown_pose: {plugin: uniform}
      plugins.samplers.base_pose: {plugin: uniform}
  - name: L
    config: "../tamp/pr2/{N}.yaml"
    train: true
    overrides:
      plugins.samplers.grasp_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      plugins.samplers.putdown_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      plugins.samplers.base_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      training: {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05}
ladder:
  scenarios: [clutter_ladder_01, clutter_ladder_02, clutter_ladder_04, clutter_ladder_06,
              clutter_ladder_08, clutter_ladder_10, clutter_ladder_12, clutter_ladder_14]
  x: [1, 2, 4, 6, 8, 10, 12, 14]
  label: objects (goal sticks)
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
