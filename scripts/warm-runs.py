#!/usr/bin/env python3
"""Whole-run wall clock of `acyclic plan`, one process per run, warm cache (issue 14's measure).

usage: scripts/warm-runs.py PROBLEM.yaml [--seeds 20] [--repeat 1] [--acyclic build/bin/acyclic]

Runs `acyclic plan PROBLEM --seed S` for S = 0 .. seeds-1 (each `repeat` times, keeping the
fastest), after one run that fills the cache. Prints per seed the status, the wall time, the
number of plan states and wall / states, then the medians over the seeds. The external robots and
scenes are found on ROS_PACKAGE_PATH, or in ACYCLIC_EXTERNAL_DATA (docs/testing.md).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import external_data  # scripts/external_data.py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("problem")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=1, help="runs per seed; the fastest is kept")
    ap.add_argument("--acyclic", default=os.path.join(ROOT, "build", "bin", "acyclic"))
    args = ap.parse_args()
    env = external_data.package_env()
    out = os.path.join(tempfile.mkdtemp(prefix="acyclic-warm-"), "plan.json")
    cmd = [args.acyclic, "plan", args.problem, "-o", out]
    subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fills the cache
    walls, per_state = [], []
    for seed in range(args.seeds):
        best = float("inf")
        for _ in range(max(1, args.repeat)):
            if os.path.exists(out):
                os.remove(out)
            t = time.perf_counter()
            subprocess.run(cmd + ["--seed", str(seed)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            best = min(best, time.perf_counter() - t)
        plan = json.load(open(out))
        n = len(plan["states"])
        walls.append(best)
        per_state.append(best / n * 1000 if n else float("inf"))
        print("seed %d: %s, %.3f s, %d states, %.2f ms per state" % (seed, plan["status"], best, n, per_state[-1]),
              flush=True)
    print("median over %d seeds: %.3f s per run, %.2f ms per state" %
          (args.seeds, statistics.median(walls), statistics.median(per_state)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
