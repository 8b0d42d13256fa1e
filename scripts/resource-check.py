#!/usr/bin/env python3
"""Resource policy check (issue 20, docs/reliability.md): every bad input of tests/data/bad
rejected with its exit code, within a peak memory budget; every plan with --time-limit T, on
inputs that pass the load-time checks (shipped problems, and the same problems with parameters
at the ends of their documented ranges), ends within T + 0.5 s, with a cold and a warm cache.

usage: scripts/resource-check.py [--acyclic build/bin/acyclic] [--limit 2] [--memory-mb 200] [--report-time]
Prints one line per run and a summary; exit 1 when a run breaks the policy.
"""
import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

import external_data  # scripts/external_data.py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_measured(cmd, env, cwd, timeout):
    """As run(), with the child's peak RSS from wait4."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = t + timeout
    while True:
        pid, status, usage = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            p.kill()
            os.wait4(p.pid, 0)
            return None, time.perf_counter() - t, 0.0, b""
        time.sleep(0.005)
    wall = time.perf_counter() - t
    err = p.stderr.read()
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, wall, usage.ru_maxrss / 1024.0, err


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--acyclic", default=os.path.join(ROOT, "build", "bin", "acyclic"))
    ap.add_argument("--limit", type=float, default=2.0, help="--time-limit of the plan runs (s)")
    ap.add_argument("--memory-mb", type=float, default=200.0, help="peak memory budget of a rejected input")
    ap.add_argument("--report-time", action="store_true",
                    help="measure the time past the limit but do not fail on it (a benchmark on a shared "
                         "machine: ctest bench_resource_check); exit codes and memory still fail")
    args = ap.parse_args()
    exe = os.path.abspath(args.acyclic)
    env = external_data.package_env()
    external = external_data.packages_found(env)
    bad = os.path.join(ROOT, "tests", "data", "bad")
    failures = 0
    worst_mem = 0.0
    n_bad = 0
    with open(os.path.join(bad, "cases.txt")) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            code, sub, file, _ = line.split("|", 3)
            extra = []
            m = re.match(r"(\S+)\s+(.*)", file)
            if m:
                file, extra = m.group(1), m.group(2).split()
            cmd = [exe, sub, file] + extra
            rc, wall, mem, err = run_measured(cmd, env, bad, 60)
            n_bad += 1
            worst_mem = max(worst_mem, mem)
            lines = [l for l in err.decode(errors="replace").splitlines() if l.strip()]
            ok = rc == int(code) and mem <= args.memory_mb and (rc != 2 or len(lines) == 1)
            if not ok:
                failures += 1
            print("%s bad %-40s exit %s (want %s) %.2f s %.0f MB%s" %
                  ("ok  " if ok else "FAIL", file, rc, code, wall, mem, "" if ok else " " + " / ".join(lines[:2])))
    # Plans with a time limit: shipped problems, and the same with parameters at their range ends.
    problems = ["hrp2_stairs", "hyq_rubble", "talos_stairs", "solo12_darpareduced", "hyq_erd_darpareduced"]
    variants = {
        "as shipped": "",
        "samples 1e6": "  samples: 1000000\n",
        "validation_resolution 1e-4": "  validation_resolution: 0.0001\n",
        "step 2e-3": "  step: 0.002\n",  # the range is (0.001, 10]
        "max_replans 1000": "  max_replans: 1000\n",  # limits::kMaxReplans
    }
    tmp = tempfile.mkdtemp(prefix="acyclic-resource-")
    n_plan = 0
    worst_over = -1e9
    try:
        for prob in problems:
            src = os.path.join(ROOT, "data", "problems", prob + ".yaml")
            if "darpareduced" in prob or "talos" in prob or "solo12" in prob:
                if not external:
                    print("skip %s: %s" % (prob, external_data.MISSING))
                    continue
            text = open(src).read()
            for name, add in variants.items():
                path = os.path.join(os.path.dirname(src), ".resource-check-%s.yaml" % prob)
                body = text
                if add:
                    key = add.split(":")[0].strip()
                    body = re.sub(r"(?m)^  %s:.*\n" % key, "", body)
                    body = body.replace("parameters:\n", "parameters:\n" + add, 1) if "parameters:\n" in body else \
                        body + "parameters:\n" + add
                with open(path, "w") as f:
                    f.write(body)
                try:
                    for cache in ("cold", "warm"):
                        cdir = os.path.join(tmp, prob + name.replace(" ", "_"))
                        if cache == "cold":
                            shutil.rmtree(cdir, ignore_errors=True)
                        e = dict(env, XDG_CACHE_HOME=cdir)
                        out = os.path.join(tmp, "plan.json")
                        if os.path.exists(out):
                            os.remove(out)
                        rc, wall, mem, err = run_measured(
                            [exe, "plan", path, "--time-limit", str(args.limit), "-o", out], e, ROOT,
                            args.limit + 60)
                        n_plan += 1
                        over = wall - args.limit
                        worst_over = max(worst_over, over)
                        ok = rc in (0, 1) and (args.report_time or wall <= args.limit + 0.5)
                        if not ok:
                            failures += 1
                        print("%s plan %-20s %-28s %s exit %s %.2f s %.0f MB" %
                              ("ok  " if ok else "FAIL", prob, name, cache, rc, wall, mem))
                finally:
                    os.remove(path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("summary: %d bad inputs (peak memory at most %.0f MB), %d plans with --time-limit %g "
          "(at most %.2f s over the limit), %d failures" % (n_bad, worst_mem, n_plan, args.limit, worst_over, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
