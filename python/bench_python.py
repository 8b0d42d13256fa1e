#!/usr/bin/env python3
"""Benchmarks of the Python module (docs/python.md, "Measured"):

1. overhead of acyclic.plan over the C++ call: wall time of the Python call minus the time of
   Planner::solve inside it (acyclic._plan_timed measures both in the same call), median over
   --runs plans of the same problem and seed with a shared set-up;
2. threads: --jobs plans (seeds 0..jobs-1) by 1 thread, then by --threads Python threads (a
   ThreadPoolExecutor) sharing one set-up; speed-up = sequential wall / threaded wall, and the
   process CPU time per wall second of each phase (> 1 only when threads run at once).

PYTHONPATH=build/python python3 python/bench_python.py [--problem data/problems/hyq_rubble.yaml]
Prints one JSON object. The machine's load (os.getloadavg) is printed too: threads cannot scale on
cores other programs use.
"""
import argparse
import json
import os
import statistics
import time
from concurrent.futures import ThreadPoolExecutor

import acyclic


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--problem", default=os.path.join(here, "..", "data", "problems", "hyq_rubble.yaml"))
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--threads", type=int, default=4)
    ap.add_argument("--jobs", type=int, default=16)
    ap.add_argument("--repeat", type=int, default=1, help="repeat the thread measurement, keep each")
    a = ap.parse_args()

    p = acyclic.load_problem(a.problem)
    setup = acyclic.prepare(p)
    acyclic.plan(p, seed=a.seed, setup=setup)  # warm-up
    overheads, totals = [], []
    for _ in range(a.runs):
        t0 = time.perf_counter()
        r, cpp = acyclic._plan_timed(p, seed=a.seed, setup=setup)
        wall = time.perf_counter() - t0
        overheads.append((wall - cpp) * 1e3)
        totals.append(wall * 1e3)
    out = {
        "problem": p.name,
        "load_before": os.getloadavg(),
        "overhead_ms": {"median": statistics.median(overheads), "max": max(overheads), "min": min(overheads)},
        "plan_ms_median": statistics.median(totals),
        "states": len(r.states),
    }
    seeds = list(range(a.jobs))
    speedups = []
    for _ in range(a.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        seq = [acyclic.plan(p, seed=s, setup=setup) for s in seeds]
        t_seq, c_seq = time.perf_counter() - t0, time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        with ThreadPoolExecutor(a.threads) as pool:
            par = list(pool.map(lambda s: acyclic.plan(p, seed=s, setup=setup), seeds))
        t_par, c_par = time.perf_counter() - t0, time.process_time() - c0
        same = all(acyclic.plan_to_json(x.plan, p).split('"timings"')[0] == acyclic.plan_to_json(y.plan, p).split('"timings"')[0]
                   for x, y in zip(seq, par))
        # cpu / wall > 1: more than one core busy at once (impossible with the GIL held); on a
        # loaded machine the wall-time speed-up also counts the larger share of CPU 4 threads get.
        speedups.append({"sequential_s": t_seq, "threads_s": t_par, "speedup": t_seq / t_par,
                         "sequential_cpu_per_wall": c_seq / t_seq, "threads_cpu_per_wall": c_par / t_par,
                         "same_plans": same})
    out["threads"] = {"threads": a.threads, "plans": a.jobs, "runs": speedups}
    out["load_after"] = os.getloadavg()
    out["cpus"] = os.cpu_count()
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
