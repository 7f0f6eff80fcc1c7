# Chitnis et al. 2016, Sec. VI-A and Table I: 50 test environments per scenario, in batches of 5; the
# learning system (L) trains each batch independently from theta = 0 with its own seed
# (the config's `training:` settings) before its 5 environments run. Only the final
# refinement is measured.
#   refinery bench examples/bench/table1.yaml --out /tmp/table1
#   refinery bench examples/bench/table1.yaml --out /tmp/table1-quick --quick
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 50
batch_size: 5
compare: [B, L]   # averages over environments both B and L solve, as the paper
systems:
  - {name: B, config: "../pick_place/scenario{N}.yaml"}                     # hand-coded + backtracking
  - {name: L, config: "../pick_place/scenario{N}_learned.yaml", train: true} # learned + randomized
  - {name: U, config: "../pick_place/scenario{N}_uniform.yaml"}             # uniform + randomized
  - {name: B+R, config: "../pick_place/scenario{N}_randomized.yaml"}        # hand-coded + randomized
# --quick: 2 environments per scenario (one batch), training capped at N = 3, L = 8.
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
