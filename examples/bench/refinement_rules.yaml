# Table I's protocol (50 environments per scenario, batches of 5, Table I's seeds) with the
# learned refinement rules of docs/learning.md beside Algorithm 1's fixed ones, all on L's
# learned samplers (trained per batch exactly as L's: the rules are fitted after them,
# from training.rule_problems runs with the fixed rules):
#   B    Table I's baseline (hand-coded samplers, backtracking), for reference
#   L    fixed iteration limit, uniform resample (Table I's L)
#   LG   learned return rule (back to the task planner once progress stalls)
#   LS   learned resample rule (the parameter most likely to resolve the failure)
#   LGS  both
#   LWV  L warm-started, with the violation rewards (warm_start.yaml's LWV), fixed rules
#   LWVS LWV with the learned resample rule
#   LVS  L with the violation rewards and the learned resample rule
#   refinery bench examples/bench/refinement_rules.yaml --out /tmp/rules
#   refinery bench examples/bench/refinement_rules.yaml --out /tmp/rules-quick --quick
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 50
batch_size: 5
compare: [L, LG, LS, LGS, LWV, LWVS, LVS]   # averages over environments all of them solve
systems:
  - {name: B, config: "../pick_place/scenario{N}.yaml"}
  - {name: L, config: "../pick_place/scenario{N}_learned.yaml", train: true}
  - name: LG
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides: {refinement.return_rule: learned}
  - name: LS
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides: {refinement.resample_rule: learned}
  - name: LGS
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides: {refinement.return_rule: learned, refinement.resample_rule: learned}
  - name: LWV
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides:
      training.warm_start: {sampler: {plugin: baseline}, problems: 5}
      training.reward_violations: true
  - name: LWVS
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides:
      training.warm_start: {sampler: {plugin: baseline}, problems: 5}
      training.reward_violations: true
      refinement.resample_rule: learned
  - name: LVS
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    overrides: {training.reward_violations: true, refinement.resample_rule: learned}
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
