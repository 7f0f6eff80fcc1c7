# Table I's protocol with a third system: LW, the learned samplers of L warm-started
# (training.warm_start, docs/learning.md): before policy gradient, theta is fitted by maximum
# likelihood to the hand-coded sampler's values in the contexts of 5 problems it refines.
# LV and LWV also give the paper's -3 for a precondition violation found before any
# motion-planner call (training.reward_violations). Everything else (features, N, L,
# epsilon, step size, seeds) is L's.
#   refinery bench examples/bench/warm_start.yaml --out /tmp/warm
#   refinery bench examples/bench/warm_start.yaml --out /tmp/warm-quick --quick
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 50
batch_size: 5
compare: [B, L, LW]   # averages over environments B, L and LW all solve (and the row's system)
systems:
  - {name: B, config: "../pick_place/scenario{N}.yaml"}
  - {name: L, config: "../pick_place/scenario{N}_learned.yaml", train: true}
  - name: LW
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides:
      training.warm_start: {sampler: {plugin: baseline}, problems: 5}
  # reward_violations: the paper's -3 also for a step refused before any planner call
  - name: LV
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides: {training.reward_violations: true}
  - name: LWV
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides:
      training.warm_start: {sampler: {plugin: baseline}, problems: 5}
      training.reward_violations: true
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
