#!/usr/bin/env bash
# Sharded campaign vs one process (issue 19, docs/planner.md "Campaigns"): the six paper
# scenarios x RUNS seeds, first unsharded (one `acyclic bench` per scenario, one after the
# other), then as 2 shards per scenario run by GNU parallel -j JOBS and merged. Prints both wall
# times, their ratio, and checks that every merged summary has the unsharded success counts and
# statuses (timings aside).
#
# usage: RUNS=1000 JOBS=2 scripts/campaign-scaling.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
ACYCLIC="${ACYCLIC:-build/bin/acyclic}"
RUNS="${RUNS:-1000}"
JOBS="${JOBS:-2}"
SCENARIOS="${SCENARIOS:-hrp2_stairs hrp2_standing hrp2_car_egress hyq_rubble hyq_race hrp2_replanning}"
OUT="${1:-$(mktemp -d)}"
mkdir -p "$OUT"
command -v parallel >/dev/null || { echo "GNU parallel is needed (apt-get install parallel)" >&2; exit 2; }
for s in $SCENARIOS; do "$ACYCLIC" bench "data/problems/$s.yaml" --runs 1 >/dev/null || true; done  # warm caches

start=$(date +%s.%N)
for s in $SCENARIOS; do
  "$ACYCLIC" bench "data/problems/$s.yaml" --runs "$RUNS" -o "$OUT/$s.one.json" >/dev/null || [[ $? -le 1 ]]
done
one=$(echo "$(date +%s.%N) - $start" | bc)

start=$(date +%s.%N)
parallel -j "$JOBS" "'$ACYCLIC' bench data/problems/{1}.yaml --runs $RUNS --shard {2}/$JOBS -o '$OUT/{1}.part{2}.jsonl' >/dev/null || [ \$? -le 1 ]" \
  ::: $SCENARIOS ::: $(seq 0 $((JOBS - 1)))
for s in $SCENARIOS; do
  "$ACYCLIC" bench --merge "$OUT/$s".part*.jsonl -o "$OUT/$s.merged.json" >/dev/null || [[ $? -le 1 ]]
done
sharded=$(echo "$(date +%s.%N) - $start" | bc)

python3 - "$OUT" $SCENARIOS <<'EOF'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
bad = 0
for n in names:
    a = json.load(open(f"{out}/{n}.one.json")); b = json.load(open(f"{out}/{n}.merged.json"))
    same = all(a[k] == b[k] for k in ("runs", "solved", "statuses", "outcome_shares"))
    bad += not same
    print(f"{n}: unsharded {a['solved']}/{a['runs']}, merged {b['solved']}/{b['runs']}: {'same' if same else 'DIFFERENT'}")
sys.exit(1 if bad else 0)
EOF
echo "wall: unsharded ${one} s, ${JOBS} shards with parallel -j ${JOBS}: ${sharded} s, ratio $(echo "scale=3; $sharded / $one" | bc)"
echo "results in $OUT"
