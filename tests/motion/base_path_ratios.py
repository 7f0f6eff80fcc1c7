#!/usr/bin/env python3
"""How far the base drives compared with the straight line, from `refinery run --json` output.

Usage: base_path_ratios.py RUN.json [RUN.json ...]  (e.g. scenario 5, seeds 1-20)

For every trajectory of group "base" (waypoints x, y, theta) it computes
  translation  = sum of the x,y distances between successive waypoints (metres),
  straight     = the x,y distance from the first to the last waypoint,
  ratio        = translation / straight (only when straight >= 5 cm: a turn on the spot has
                 no meaningful ratio and is listed apart),
  rotation     = sum of |theta steps| (radians; the planner hands back unwrapped angles),
  rot_straight = |last theta - first theta| taken the short way round,
and prints one line per motion and then count, median and max of the ratios. Rotation is kept
apart from translation because metres and radians do not add up to a length; the rotation
figures say whether the base spins more than it has to.
"""
import json
import math
import statistics
import sys

MIN_STRAIGHT = 0.05


def wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def base_motions(run):
    for t in run.get("trajectories", []):
        if t.get("group") == "base" and len(t.get("waypoints", [])) >= 2:
            yield t["waypoints"]


def figures(w):
    translation = sum(math.dist(a[:2], b[:2]) for a, b in zip(w, w[1:]))
    rotation = sum(abs(b[2] - a[2]) for a, b in zip(w, w[1:]))
    straight = math.dist(w[0][:2], w[-1][:2])
    rot_straight = abs(wrap(w[-1][2] - w[0][2]))
    return translation, straight, rotation, rot_straight


def main(paths):
    ratios, spins = [], 0
    print("file  motion  waypoints  translation_m  straight_m  ratio  rotation_rad  rot_straight_rad")
    for path in paths:
        with open(path) as f:
            run = json.load(f)
        for k, w in enumerate(base_motions(run)):
            tr, st, rot, rst = figures(w)
            ratio = tr / st if st >= MIN_STRAIGHT else float("nan")
            if st >= MIN_STRAIGHT:
                ratios.append(ratio)
            else:
                spins += 1
            print(f"{path}  {k}  {len(w)}  {tr:.3f}  {st:.3f}  {ratio:.3f}  {rot:.3f}  {rst:.3f}")
    if ratios:
        print(f"base motions: {len(ratios)} (+{spins} turning on the spot); ratio median "
              f"{statistics.median(ratios):.3f}, max {max(ratios):.3f}; over 2: "
              f"{sum(r > 2.0 for r in ratios)}")
    else:
        print("no base motions")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
