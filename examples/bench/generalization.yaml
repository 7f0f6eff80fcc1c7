# One sampler for the robot, not for the scenario ([H4]): Table I's test environments, with
#   L   trained per batch on its own scenario (Table I's protocol),
#   M   one set of weights trained once on a mix of all five scenarios
#       (examples/pick_place/mix_learned.yaml -> weights/mix.yaml), on other seeds than the
#       test environments,
#   M-4 the same mix without scenario 4 (weights/mix_but4.yaml): scenario 4 is held out,
# and B for reference. M and M-4 do not train here: their weights are shipped.
#   refinery bench examples/bench/generalization.yaml --out /tmp/generalization
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 50
batch_size: 5
compare: [B, L, M, M-4]
systems:
  - {name: B, config: "../pick_place/scenario{N}.yaml"}
  - {name: L, config: "../pick_place/scenario{N}_learned.yaml", train: true}
  - name: M
    config: "../pick_place/scenario{N}_learned.yaml"
    overrides: {weights: weights/mix.yaml}
  - name: M-4
    config: "../pick_place/scenario{N}_learned.yaml"
    overrides: {weights: weights/mix_but4.yaml}
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
