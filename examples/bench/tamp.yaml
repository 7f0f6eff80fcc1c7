# The TAMP suite: the problems of examples/tamp/ (Lagriffoul et al. 2018's benchmarks and the
# clutter ladder, written for pr2_lite: examples/tamp/PROVENANCE.md), each a named scenario whose
# run config is examples/tamp/<name>.yaml. Every problem is a scene file, so its 20 test
# environments are 20 run seeds of the same problem (the seeds derive from `seed`).
# One run config serves all three systems: B runs it as it is (hand-coded samplers,
# randomized refinement), U and L replace its samplers through `overrides:`, and L trains
# per batch from theta = 0 (the protocol of table1.yaml), with the training settings of
# examples/pick_place/scenario1_learned.yaml.
#   refinery bench examples/bench/tamp.yaml --out /tmp/tamp --jobs 2
#   refinery bench examples/bench/tamp.yaml --out /tmp/tamp-quick --quick
seed: 1
scenarios: [hanoi_3, hanoi_4, hanoi_5, hanoi_6, blocks_03, blocks_05, blocks_08, blocks_10,
            clutter, nonmono, sussman, swap, set_table_far, clutter_ladder_01, clutter_ladder_02,
            clutter_ladder_04, clutter_ladder_06, clutter_ladder_08, clutter_ladder_10, clutter_ladder_12,
            clutter_ladder_14]
environments: 20
batch_size: 20    # L trains once per scenario (5: four trainings per scenario, as Table I)
compare: [B, L]   # averages over environments both B and L solve, as the paper
validate_with: fcl  # every solved run's trajectories re-checked in FCL (runs.jsonl: validated)
systems:
  - {name: B, config: "../tamp/{N}.yaml"}   # hand-coded + randomized, as the config is
  - name: U                                 # uniform + randomized
    config: "../tamp/{N}.yaml"
    overrides:
      plugins.samplers.grasp_pose: {plugin: uniform}
      plugins.samplers.putdown_pose: {plugin: uniform}
      plugins.samplers.base_pose: {plugin: uniform}
  - name: L                                 # learned + randomized, trained per batch
    config: "../tamp/{N}.yaml"
    train: true
    overrides:
      plugins.samplers.grasp_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      plugins.samplers.putdown_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      plugins.samplers.base_pose: {plugin: learned, features: [target_distance, obstruction_approach, rbf]}
      training: {problems: 20, samples_per_problem: 16, episode_length: 4, step_size: 0.05}
# The clutter ladder: the same clutter layout with 1 to 14 goal sticks (ladder.csv, ladder.svg).
ladder:
  scenarios: [clutter_ladder_01, clutter_ladder_02, clutter_ladder_04, clutter_ladder_06,
              clutter_ladder_08, clutter_ladder_10, clutter_ladder_12, clutter_ladder_14]
  x: [1, 2, 4, 6, 8, 10, 12, 14]
  label: objects (goal sticks)
# --quick: 2 environments per scenario (one batch), training capped at N = 3, L = 8.
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
