# Blocks world with 10 cubes (Lagriffoul et al. 2018, problem 2; geometry from
# problems/tmp-benchmark-data/problem2/blocksworld_xml/blocksworldJ.xml of
# caelan/pybullet-planning, rebuilt for pr2_lite). block_a stands alone mid-table; the other
# cubes start in two stacks, b, d, f, h, ... on the blue tray and c, e, g, ... on the red tray
# (an object with no `on:` stands on the one below it). Goal (in the run config): one tower,
# block_a at the bottom, then b, c, d, ... in order. Blocks 0.06 x 0.06 x 0.08 m (the
# benchmark: 0.08 m cubes; 2 cm lower than blocks_08's, so that the tower of ten ends about
# where blocks_08's tower of eight does);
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
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    on: table
    position: [0.82, 0.0]
  - name: block_b  # on the blue tray
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    on: table
    position: [0.8, 0.4]
  - name: block_d  # on block_b
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, 0.4, 0.920]
  - name: block_f  # on block_d
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, 0.4, 1.000]
  - name: block_h  # on block_f
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, 0.4, 1.080]
  - name: block_j  # on block_h
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, 0.4, 1.160]
  - name: block_c  # on the red tray
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    on: table
    position: [0.8, -0.4]
  - name: block_e  # on block_c
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, -0.4, 0.920]
  - name: block_g  # on block_e
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, -0.4, 1.000]
  - name: block_i  # on block_g
    shape: {type: box, size: [0.06, 0.06, 0.08]}
    position: [0.8, -0.4, 1.080]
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
  - name: spare3
    on: table
    position: [0.8, 0.6]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: spare4
    on: table
    position: [0.8, -0.6]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
