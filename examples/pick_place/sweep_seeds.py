#!/usr/bin/env python3
"""Runs `refinery run` over seeds 1..N of every paper scenario for the given systems and
prints a Markdown table of solve rate and mean motion-planner calls of the final
refinement (the numbers of docs/refinement.md).

usage: sweep_seeds.py [--refinery build/bin/refinery] [--seeds 20] [--time-limit 60]
                      [--systems B,B+R,U,L] [--scenarios 1,2,3,4,5] [--jobs 2]
                      [--weights FILE]   # L only: in place of the config's weights
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SYSTEMS = {  # system -> config file name pattern
    "B": "scenario{n}.yaml",
    "B+R": "scenario{n}_randomized.yaml",
    "U": "scenario{n}_uniform.yaml",
    "L": "scenario{n}_learned.yaml",  # learned samplers with the trained weights/scenarioN.yaml
}


def run_one(refinery, config, seed, time_limit, extra=()):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as out:
        path = out.name
    try:
        subprocess.run([refinery, "run", config, "--seed", str(seed), "--json", path,
                        "--time-limit", str(time_limit), *extra],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return {"solved": False, "status": "crashed", "final_refinement": {"mp_calls": 0}}
    finally:
        if os.path.exists(path):
            os.unlink(path)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--refinery", default=os.path.join(HERE, "..", "..", "build", "bin", "refinery"))
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--time-limit", type=float, default=60.0)
    parser.add_argument("--systems", default="B,B+R,U")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--scenarios", default="1,2,3,4,5")
    parser.add_argument("--weights", default="")
    args = parser.parse_args()
    systems = args.systems.split(",")
    print("| scenario | system | solved | mean MP calls (solved) | mean MP time (s) | mean wall (s) |")
    print("|---|---|---|---|---|---|")
    for n in [int(x) for x in args.scenarios.split(",")]:
        for system in systems:
            config = os.path.join(HERE, SYSTEMS[system].format(n=n))
            extra = ["--weights", args.weights] if system == "L" and args.weights else []
            with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
                runs = list(pool.map(lambda s: run_one(args.refinery, config, s, args.time_limit, extra),
                                     range(1, args.seeds + 1)))
            solved = [r for r in runs if r.get("solved")]
            calls = [r["final_refinement"]["mp_calls"] for r in solved]
            times = [r["final_refinement"]["mp_time_s"] for r in solved]
            walls = [r.get("wall_time_s", 0.0) for r in runs]
            mean = lambda xs: f"{statistics.mean(xs):.2f}" if xs else "-"
            print(f"| {n} | {system} | {len(solved)}/{len(runs)} | {mean(calls)} | {mean(times)} | {mean(walls)} |",
                  flush=True)


if __name__ == "__main__":
    main()
