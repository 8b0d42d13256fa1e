#!/usr/bin/env python3
"""Scaling benchmark of issue 16: the same smooth terrain meshed at several triangle counts.

For each count it generates the terrain and the HyQ problem with scripts/make-terrain.py
(into --work-dir, nothing is committed), times the scene load (`acyclic info SCENE`), runs
`acyclic bench PROBLEM --runs N -o JSON` under `/usr/bin/time -f %M` (peak RSS) and prints one
markdown table row: medians over the runs of the per-step time (guide + contacts over the
states, as `acyclic bench` defines it), of the guide time and of the contact generation time,
the success count and the peak RSS. docs/performance.md quotes its output.

    scripts/terrain-scaling.py --acyclic build/bin/acyclic --sizes 1000,10000,100000 --runs 10

--check-ratio R exits with 1 when the largest size's per-step or guide median exceeds R times
the smallest's, or a size solves fewer runs than the smallest; --check-rss MB and --check-load S
when a size's peak RSS or scene load exceeds them (the long benchmark's targets).
Python 3 standard library only.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--acyclic", required=True, help="the acyclic executable")
    ap.add_argument("--sizes", default="1000,10000,100000", help="triangle counts, comma separated")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--work-dir", default=None, help="where the meshes go (default: a folder beside the executable)")
    ap.add_argument("--check-ratio", type=float, default=0.0)
    ap.add_argument("--check-rss", type=float, default=0.0, help="MB: exit 1 when a size's peak RSS exceeds it")
    ap.add_argument("--check-load", type=float, default=0.0, help="s: exit 1 when a size's scene load exceeds it")
    a = ap.parse_args()
    work = a.work_dir or os.path.join(os.path.dirname(os.path.abspath(a.acyclic)), "..", "terrain")
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("XDG_CACHE_HOME", os.path.join(work, "cache"))
    rows = []
    print("| triangles | load | per step (median) | guide (median) | contacts: generate (median) | solved | peak RSS |")
    print("|---|---|---|---|---|---|---|")
    for n in [int(s) for s in a.sizes.split(",") if s]:
        prefix = os.path.join(work, "t%d" % n)
        r = run([sys.executable, os.path.join(HERE, "make-terrain.py"), "--triangles", str(n), "-o", prefix])
        if r.returncode != 0:
            sys.exit("make-terrain.py failed: " + r.stderr)
        t0 = time.monotonic()
        r = run([a.acyclic, "info", prefix + ".scene.yaml"], env=env)
        load = time.monotonic() - t0
        if r.returncode != 0:
            sys.exit("acyclic info failed: " + r.stderr)
        tris = n
        for line in r.stdout.splitlines():
            if "triangles" in line and "obstacles" in line:
                tris = int(line.split(",")[1].split()[0])
        out = prefix + ".bench.json"
        r = run(["/usr/bin/time", "-f", "%M", a.acyclic, "bench", prefix + ".problem.yaml", "--runs", str(a.runs),
                 "--seed", str(a.seed), "-o", out], env=env)
        if not os.path.exists(out):
            sys.exit("acyclic bench failed (%d): %s" % (r.returncode, r.stderr))
        rss_mb = int(r.stderr.strip().splitlines()[-1]) / 1024.0
        with open(out) as f:
            j = json.load(f)
        per_step, guide, generate = [], [], []
        for rec in j["per_run"]:
            ms = rec.get("ms", {})
            states = max(1, rec.get("states", 1))
            per_step.append((ms.get("guide", 0) + ms.get("contacts", 0)) / states)
            guide.append(ms.get("guide", 0))
            generate.append(ms.get("generate", 0))
        row = dict(triangles=tris, load=load, per_step=statistics.median(per_step), guide=statistics.median(guide),
                   generate=statistics.median(generate), solved=j["solved"], runs=j["runs"], rss=rss_mb)
        rows.append(row)
        print("| %d | %.2f s | %.2f ms | %.1f ms | %.1f ms | %d / %d | %.0f MB |" %
              (tris, load, row["per_step"], row["guide"], row["generate"], row["solved"], row["runs"], rss_mb),
              flush=True)
    over = ["%d triangles: peak RSS %.0f MB > %g MB" % (r["triangles"], r["rss"], a.check_rss)
            for r in rows if a.check_rss > 0 and r["rss"] > a.check_rss]
    over += ["%d triangles: load %.2f s > %g s" % (r["triangles"], r["load"], a.check_load)
             for r in rows if a.check_load > 0 and r["load"] > a.check_load]
    if over:
        print("resource target missed: " + "; ".join(over))
        sys.exit(1)
    if a.check_rss > 0 or a.check_load > 0:
        print("peak RSS and load within target (%s)" %
              ", ".join(x for x in ["%g MB" % a.check_rss if a.check_rss > 0 else "",
                                    "%g s" % a.check_load if a.check_load > 0 else ""] if x))
    if a.check_ratio > 0 and len(rows) >= 2:
        lo, hi = rows[0], rows[-1]
        bad = []
        if hi["per_step"] > a.check_ratio * lo["per_step"]:
            bad.append("per step %.2f ms > %g x %.2f ms" % (hi["per_step"], a.check_ratio, lo["per_step"]))
        if hi["guide"] > a.check_ratio * lo["guide"]:
            bad.append("guide %.1f ms > %g x %.1f ms" % (hi["guide"], a.check_ratio, lo["guide"]))
        if any(r["solved"] < lo["solved"] for r in rows):
            bad.append("fewer runs solved than at %d triangles" % lo["triangles"])
        if bad:
            print("scaling target missed: " + "; ".join(bad))
            sys.exit(1)
        print("scaling within %g x from %d to %d triangles" % (a.check_ratio, lo["triangles"], hi["triangles"]))


if __name__ == "__main__":
    main()
