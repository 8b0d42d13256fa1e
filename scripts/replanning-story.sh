#!/usr/bin/env bash
# The whole replanning story of data/problems/hrp2_replanning.yaml (first plan, then each edit
# and its replan; `acyclic plan` runs it all) over seeds FIRST .. FIRST+SEEDS-1, with
# `acyclic verify` on every plan written. Writes OUT/story.json (one entry per seed, read by
# scripts/results-report.py) and prints "complete C / SEEDS, plans verified V / P".
# A story is complete when its first plan and every replan are solved.
#
#   scripts/replanning-story.sh [SEEDS] [FIRST]        # default 100 seeds from 0
#
# Environment: ACYCLIC (the CLI, default build/bin/acyclic), OUT (default docs/results),
# PROBLEM (default data/problems/hrp2_replanning.yaml), PYTHON (default /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/.."
SEEDS="${1:-100}"
FIRST="${2:-0}"
ACYCLIC="${ACYCLIC:-build/bin/acyclic}"
OUT="${OUT:-docs/results}"
PROBLEM="${PROBLEM:-data/problems/hrp2_replanning.yaml}"
PYTHON="${PYTHON:-/usr/bin/python3}"
[[ -x "$ACYCLIC" ]] || { echo "replanning-story: $ACYCLIC not found (build it, or set ACYCLIC=...)" >&2; exit 2; }
mkdir -p "$OUT"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/story.jsonl"
for ((seed = FIRST; seed < FIRST + SEEDS; ++seed)); do
  rc=0
  "$ACYCLIC" plan "$PROBLEM" --seed "$seed" -o "$tmp/s$seed.json" >"$tmp/out" 2>&1 || rc=$?
  plans=0 valid=0
  for f in "$tmp"/s"$seed".json "$tmp"/s"$seed".edit*.json; do
    [[ -f "$f" ]] || continue
    plans=$((plans + 1))
    if "$ACYCLIC" verify "$PROBLEM" "$f" --allow-partial >/dev/null 2>&1; then valid=$((valid + 1)); fi
  done
  "$PYTHON" - "$tmp/out" "$seed" "$rc" "$plans" "$valid" >>"$tmp/story.jsonl" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
ms = sum(float(g) + float(c) for g, c in re.findall(r"guide ([0-9.]+) \+ contacts ([0-9.]+)", text))
first = bool(re.search(r"^\S+: solved \(seed", text, re.M))
replans = len(re.findall(r"^  replan: solved", text, re.M))
edits = len(re.findall(r"^edit \d+ ", text, re.M))
fail = re.findall(r"^  contact planning failed .*$", text, re.M)
rc = int(sys.argv[3])
print(json.dumps({"seed": int(sys.argv[2]), "exit": rc, "first_solved": first, "edits": edits,
                  "replans_solved": replans, "plans": int(sys.argv[4]), "verified": int(sys.argv[5]),
                  "complete": first and rc == 0 and edits > 0 and replans == edits, "ms": ms,
                  "failures": [f.strip() for f in fail]}))
PY
  rm -f "$tmp"/s"$seed"*.json
  printf '.'
done
echo
"$PYTHON" - "$tmp/story.jsonl" "$OUT/story.json" <<'PY'
import json, sys
seeds = [json.loads(l) for l in open(sys.argv[1])]
json.dump({"problem": "hrp2_replanning", "edits": max(s["edits"] for s in seeds), "seeds": seeds},
          open(sys.argv[2], "w"), indent=1)
c = sum(s["complete"] for s in seeds)
p = sum(s["plans"] for s in seeds)
v = sum(s["verified"] for s in seeds)
print(f"replanning story: complete {c} / {len(seeds)}, plans verified {v} / {p}")
PY
