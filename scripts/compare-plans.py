#!/usr/bin/env python3
"""Checks that two builds of acyclic plan the same: same plan files, byte for byte, timings aside.

    scripts/compare-plans.py --before OLD/bin/acyclic --after build/bin/acyclic \\
        --seeds 100 data/problems/hrp2_stairs.yaml data/problems/hyq_rubble.yaml ...

For every problem and seed 0 .. N-1 both binaries run `acyclic plan PROBLEM --seed S -o FILE`.
The two plan files (JSON) are compared after removing the measured wall-clock times (the
top-level "timings" object, the only part of a plan that may differ between two runs of the
same problem and seed). Prints one line per problem (identical / differing seeds) and exits
with 1 when any plan differs or any run fails; `--before` may also be a directory of plan
files named PROBLEM-STEM.SEED.json written by an earlier `--save DIR` run.

Used for refactorings and optimisations that must not change a plan (docs/performance.md,
issue 18's byte-identity check). Python 3 standard library only.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def plan(acyclic, problem, seed, out, time_limit):
    if os.path.exists(out):
        os.remove(out)
    cmd = [acyclic, "plan", problem, "--seed", str(seed), "-o", out]
    if time_limit:
        cmd += ["--time-limit", str(time_limit)]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # exit 1: not solved (the plan file still says why); 2: bad input
    if r.returncode not in (0, 1) or not os.path.exists(out):
        raise RuntimeError("%s (seed %d): exit %d: %s" % (problem, seed, r.returncode, r.stderr.strip()))


def canonical(path):
    with open(path) as f:
        doc = json.load(f)
    doc.pop("timings", None)
    return json.dumps(doc, sort_keys=True, indent=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", required=True, help="acyclic binary of the reference, or a --save directory")
    ap.add_argument("--after", required=True, help="acyclic binary under test")
    ap.add_argument("--seeds", type=int, default=100, help="seeds 0 .. N-1 (default 100)")
    ap.add_argument("--time-limit", type=float, default=0, help="per-plan time limit (s) passed to both")
    ap.add_argument("--save", help="also keep the --after plans in this directory (a later --before)")
    ap.add_argument("problems", nargs="+")
    args = ap.parse_args()
    if args.save:
        os.makedirs(args.save, exist_ok=True)
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for problem in args.problems:
            stem = os.path.splitext(os.path.basename(problem))[0]
            same, differ = 0, []
            for seed in range(args.seeds):
                a = os.path.join(tmp, "after.json")
                try:
                    if os.path.isdir(args.before):
                        b = os.path.join(args.before, "%s.%d.json" % (stem, seed))
                    else:
                        b = os.path.join(tmp, "before.json")
                        plan(args.before, problem, seed, b, args.time_limit)
                    plan(args.after, problem, seed, a, args.time_limit)
                except RuntimeError as e:
                    print("error: %s" % e, file=sys.stderr)
                    failed = True
                    differ.append(seed)
                    continue
                if canonical(a) == canonical(b):
                    same += 1
                else:
                    differ.append(seed)
                if args.save:
                    os.replace(a, os.path.join(args.save, "%s.%d.json" % (stem, seed)))
            print("%-40s %d/%d identical%s" % (stem, same, args.seeds,
                                              "" if not differ else ", differ: seeds %s" % differ[:20]))
            failed = failed or bool(differ)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
