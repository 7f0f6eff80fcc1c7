# A sweep: one command (or one Slurm array) runs a whole ablation. L's training step size x
# its grasp sampler's features, expanded into one system per combination (named after it,
# e.g. "L[step_size=0.01,features=target_distance+rbf]"), against B.
#   refinery bench examples/bench/sweep.yaml --out /tmp/sweep
#   refinery bench examples/bench/sweep.yaml --out /tmp/sweep-quick --quick
seed: 1
scenarios: [1, 4]
environments: 10
batch_size: 5
compare: [B]   # averages over environments B solves (and the row's system)
systems:
  - {name: B, config: "../pick_place/scenario{N}.yaml"}
  - name: L
    config: "../pick_place/scenario{N}_learned.yaml"
    train: true
    grid:   # run config keys, dotted, each with its values
      training.step_size: [0.01, 0.05]
      plugins.samplers.grasp_pose.features:
        - [target_distance, rbf]
        - [target_distance, obstruction_distance, obstruction_approach, height, rbf, putdown_alignment]
quick: {environments: 2, training_problems: 2, samples_per_problem: 4}
