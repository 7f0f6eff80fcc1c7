# Tower of Hanoi with 5 discs (Lagriffoul et al. 2018, problem 1; geometry from
# problems/tmp-benchmark-data/problem1/hanoi_xml/hanoi5.xml of caelan/pybullet-planning,
# rebuilt for pr2_lite). Three peg spots on one narrow table (the benchmark's triangle of pegs,
# spread out for a PR2 hand); the discs, d1 the smallest, start stacked on peg1: each disc
# stands on the one below it (no `on:`, its bottom on the lower disc's top). Goal (in the
# run config): the same tower on peg3, never a wider disc on a narrower one. Discs are
# 0.10 m high (the benchmark's 0.065 m without its handle, taller for pr2_lite's side grasp), radii 0.03, 0.035, 0.04, 0.045, 0.05 m
# (the benchmark's 0.03-0.08 m, shrunk into a PR2 side grasp). The pegs are regions, not rods.
tables:
  # the benchmark's table_narrow: 0.68 x 0.85 m
  - name: table
    position: [1.0, 0.0]
    top: [0.65, 0.85]
    thickness: 0.2
    height: 0.6
objects:
  - name: d5  # on the table at peg1
    shape: {type: cylinder, radius: 0.05, height: 0.1}
    position: [0.76, 0.17, 0.850]
  - name: d4  # on d5
    shape: {type: cylinder, radius: 0.045, height: 0.1}
    position: [0.76, 0.17, 0.950]
  - name: d3  # on d4
    shape: {type: cylinder, radius: 0.04, height: 0.1}
    position: [0.76, 0.17, 1.050]
  - name: d2  # on d3
    shape: {type: cylinder, radius: 0.035, height: 0.1}
    position: [0.76, 0.17, 1.150]
  - name: d1  # on d2
    shape: {type: cylinder, radius: 0.03, height: 0.1}
    position: [0.76, 0.17, 1.250]
regions:
  - name: peg1
    on: table
    position: [0.76, 0.17]
    size: [0.1, 0.1]
    color: [0.9, 0.6, 0.2, 1.0]
  - name: peg2
    on: table
    position: [0.86, 0.0]
    size: [0.1, 0.1]
    color: [0.6, 0.6, 0.6, 1.0]
  - name: peg3
    on: table
    position: [0.76, -0.17]
    size: [0.1, 0.1]
    color: [0.2, 0.7, 0.3, 1.0]
robot:
  base: [0.0, 0.0, 0.0]
  torso: 0.3
  group_states: {left_arm: untucked, right_arm: untucked}
