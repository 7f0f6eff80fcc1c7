# The learned refinement rules on the real PR2 (examples/pick_place/pr2/), Table I's protocol
# on 20 environments per scenario (4 batches of 5; the full 50 take about an hour on two
# cores): B, L, LS (L with the learned resample rule) and LWVS (LS warm-started, with the
# violation rewards: training.warm_start and training.reward_violations, docs/learning.md).
#   refinery bench examples/bench/refinement_rules_pr2.yaml --out /tmp/rules-pr2
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 20
batch_size: 5
compare: [B, L, LS, LWVS]
systems:
  - {name: B, config: "../pick_place/pr2/scenario{N}.yaml"}
  - {name: L, config: "../pick_place/pr2/scenario{N}_learned.yaml", train: true}
  - name: LS
    config: "../pick_place/pr2/scenario{N}_learned.yaml"
    train: true
    overrides: {refinement.resample_rule: learned}
  - name: LWVS
    config: "../pick_place/pr2/scenario{N}_learned.yaml"
    train: true
    overrides:
      training.warm_start: {sampler: {plugin: baseline}, problems: 5}
      training.reward_violations: true
      refinement.resample_rule: learned
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
