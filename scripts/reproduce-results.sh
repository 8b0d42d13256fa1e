#!/usr/bin/env bash
# Reproduces docs/results.md (issue 7: the paper's Tables I-IV): `acyclic bench` on the six
# scenario files, `acyclic calibrate` on HRP-2 stairs (Table I), the whole replanning story
# (plan + three edits + replans, every plan verified) over several seeds, then the tables and
# PNG plots of docs/results.md regenerated from the JSON by scripts/results-report.py
# (python3-matplotlib for the plots: ACYCLIC_WITH_RESULTS=1 scripts/install-deps.sh; not needed by
# the build or the tests).
#
#   scripts/reproduce-results.sh [RUNS]          # RUNS per scenario, default 1000
#
# Environment: ACYCLIC (the CLI, default build/bin/acyclic), OUT (results folder, default
# docs/results), STORY_SEEDS (replanning stories, default 100), CAL_SAMPLES (default 10000),
# SCENARIOS (space-separated subset), TERRAINS / TERRAIN_RUNS / SKIP_TERRAINS=1 (issue 17's
# terrains, below), SKIP_CAL=1 / SKIP_STORY=1 (keep the JSON already in OUT; the story is
# scripts/replanning-story.sh),
# PYTHON (default /usr/bin/python3), REPORT (the Markdown file whose generated part is
# rewritten, default docs/results.md).
set -euo pipefail
cd "$(dirname "$0")/.."

RUNS="${1:-1000}"
ACYCLIC="${ACYCLIC:-build/bin/acyclic}"
OUT="${OUT:-docs/results}"
STORY_SEEDS="${STORY_SEEDS:-100}"
CAL_SAMPLES="${CAL_SAMPLES:-10000}"
PYTHON="${PYTHON:-/usr/bin/python3}"  # Debian's, where python3-matplotlib is installed
SCENARIOS="${SCENARIOS:-hrp2_stairs hrp2_standing hrp2_car_egress hyq_rubble hyq_race hrp2_replanning}"
# Issue 17's terrains, benched with --verify (TERRAIN_RUNS each, default RUNS; SKIP_TERRAINS=1 to
# skip). The paper-era mesh problems and Solo12 need hpp-environments and example-robot-data on
# the package search path (ROS_PACKAGE_PATH, or ACYCLIC_EXTERNAL_DATA: docs/testing.md) and are
# skipped without them.
TERRAINS="${TERRAINS:-hyq_ramp_20 hyq_ramp_25 hyq_ramp_20_down hrp2_gap_30 hrp2_gap_40 hrp2_steps_20 hyq_stepping_stones hrp2_paper_polaris hrp2_paper_stair_bauzil hyq_paper_darpa solo12_darpareduced}"
TERRAIN_RUNS="${TERRAIN_RUNS:-$RUNS}"
export ACYCLIC STORY_SEEDS CAL_SAMPLES
[[ -x "$ACYCLIC" ]] || { echo "reproduce-results: $ACYCLIC not found (build it, or set ACYCLIC=...)" >&2; exit 2; }
mkdir -p "$OUT"
# The public robots and scenes resolve package:// URIs through ROS_PACKAGE_PATH (with
# ACYCLIC_EXTERNAL_DATA's robots/ and scenes/ put in front of it).
eval "$(python3 -c 'import sys; sys.path.insert(0, "scripts"); import external_data as e, shlex
env = e.package_env(); print("export ROS_PACKAGE_PATH=" + shlex.quote(env.get("ROS_PACKAGE_PATH", "")))
print("EXTERNAL=" + ("1" if e.packages_found(env) else "0"))')"

load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
commit="$(git rev-parse --short HEAD)"  # the tree when the runs start

for s in $SCENARIOS; do
  echo "== bench $s ($RUNS runs)"
  # Exit 1 = some run failed: that is a result, not an error.
  "$ACYCLIC" bench "data/problems/$s.yaml" --runs "$RUNS" -o "$OUT/$s.json" | tee "$OUT/$s.txt" || [[ $? -eq 1 ]]
done

if [[ "${SKIP_TERRAINS:-0}" != "1" ]]; then
  for s in $TERRAINS; do
    if [[ ( "$s" == *_paper_* || "$s" == solo12_* ) && "$EXTERNAL" != "1" ]]; then
      echo "== $s skipped: example-robot-data / hpp-environments not found (docs/testing.md)"
      continue
    fi
    echo "== bench $s ($TERRAIN_RUNS runs, verified)"
    "$ACYCLIC" bench "data/problems/$s.yaml" --runs "$TERRAIN_RUNS" --verify -o "$OUT/$s.json" | tee "$OUT/$s.txt" || [[ $? -eq 1 ]]
  done
fi

if [[ "${SKIP_CAL:-0}" != "1" ]]; then
  echo "== calibrate hrp2_stairs ($CAL_SAMPLES samples)"
  "$ACYCLIC" calibrate data/problems/hrp2_stairs.yaml --samples "$CAL_SAMPLES" \
    --json "$OUT/calibration_hrp2_stairs.json" | tee "$OUT/calibration_hrp2_stairs.txt"
fi

if [[ "${SKIP_STORY:-0}" != "1" ]]; then
  echo "== replanning story, seeds 0-$((STORY_SEEDS - 1))"
  ACYCLIC="$ACYCLIC" OUT="$OUT" PYTHON="$PYTHON" scripts/replanning-story.sh "$STORY_SEEDS"
fi

"$PYTHON" - "$OUT/machine.json" "$RUNS" "$load_before" "$started" "$commit" <<'EOF'
import json, os, subprocess, sys
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "src", "include", "apps"],
                       capture_output=True, text=True).stdout.strip()
json.dump({"commit": sys.argv[5] + (" (+ uncommitted changes in src/include/apps)" if dirty else ""),
           "date": sys.argv[4], "nproc": os.cpu_count(), "cpu": cpu, "load_before": sys.argv[3],
           "load_after": " ".join(open("/proc/loadavg").read().split()[:3]),
           "command": f"ACYCLIC={os.environ['ACYCLIC']} STORY_SEEDS={os.environ['STORY_SEEDS']} "
                      f"CAL_SAMPLES={os.environ['CAL_SAMPLES']} scripts/reproduce-results.sh {sys.argv[2]}"},
          open(sys.argv[1], "w"), indent=1)
EOF

"$PYTHON" scripts/results-report.py "$OUT" "${REPORT:-docs/results.md}"
