# Table I on the real PR2 (examples/models/pr2: Willow Garage's URDF and meshes, collision
# meshes as convex hulls, checked with FCL; pr2.srdf written here), in the paper's geometry: the target can
# where the model's arms reach it and the table centred on it (`layout: reach` in every
# system config), so the 0.13-0.25 m obstruction ring lies all round the can. The
# protocol is table1.yaml's (Chitnis et al. 2016, Sec. VI-A): L trains every batch from
# theta = 0 with the configs' N, L and epsilon before its environments run.
#   refinery bench examples/bench/table1_pr2.yaml --out /tmp/pr2bench --jobs 2
# Scenario 5's configs widen the square of base poses (`base_square: 1.8`) and put the
# hand-coded base spots 0.8 m from a target: the real PR2 must stand that far back to reach
# over the table (pr2_lite's 1 m square and 0.5 m spots put its torso into the table edge).
seed: 1
scenarios: [1, 2, 3, 4, 5]
environments: 50
batch_size: 5
compare: [B, L]
systems:
  - {name: B, config: "../pick_place/pr2/scenario{N}.yaml"}                     # hand-coded + backtracking
  - {name: L, config: "../pick_place/pr2/scenario{N}_learned.yaml", train: true} # learned + randomized
  - {name: U, config: "../pick_place/pr2/scenario{N}_uniform.yaml"}             # uniform + randomized
  - {name: B+R, config: "../pick_place/pr2/scenario{N}_randomized.yaml"}        # hand-coded + randomized
quick: {environments: 2, training_problems: 3, samples_per_problem: 8}
