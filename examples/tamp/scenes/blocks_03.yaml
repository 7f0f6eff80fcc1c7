# Blocks world with 3 cubes (Lagriffoul et al. 2018, problem 2; geometry from
# problems/tmp-benchmark-data/problem2/blocksworld_xml/blocksworldC.xml of
# caelan/pybullet-planning, rebuilt for pr2_lite). block_a stands alone mid-table; the other
# cubes start in two stacks, b, d, f, h, ... on the blue tray and c, e, g, ... on the red tray
# (an object with no `on:` stands on the one below it). Goal (in the run config): one tower,
# block_a at the bottom, then b, c, d, ... in order. Blocks 0.06 x 0.06 x 0.10 m (the benchmark: 0.08 m cubes; taller for pr2_lite's side grasp);
# both trays at table height on the one table (the benchmark's red tray is 0.45 m lower and
# both trays stand beside its table); no ceiling (see examples/tamp/PROVENANCE.md). Spare spots
# take cubes that are in the way.
tables:
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 1.5]
    thickness: 0.2
    height: 0.6
objects:
  - name: block_a  # alone mid-table
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    on: table
    position: [0.82, 0.0]
  - name: block_b  # on the blue tray
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    on: table
    position: [0.8, 0.4]
  - name: block_c  # on the red tray
    shape: {type: box, size: [0.06, 0.06, 0.1]}
    on: table
    position: [0.8, -0.4]
regions:
  - name: blue_tray
    on: table
    position: [0.8, 0.4]
    size: [0.2, 0.2]
    color: [0.2, 0.4, 1.0, 1.0]
  - name: red_tray
    on: table
    position: [0.8, -0.4]
    size: [0.2, 0.2]
    color: [1.0, 0.2, 0.2, 1.0]
  - name: spare1
    on: table
    position: [0.8, 0.2]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: spare2
    on: table
    position: [0.8, -0.2]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
