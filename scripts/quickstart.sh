#!/usr/bin/env bash
# README command (1): installs the Debian packages, builds acyclic in Release, plans the
# embedded default problem (HRP-2 climbing three 15 cm steps with a handrail,
# data/problems/hrp2_stairs.yaml) and re-checks the plan with `acyclic verify`.
# Idempotent: re-running rebuilds only what changed and rewrites build/hrp2_stairs.plan.json
# and build/hrp2_stairs.html (outputs of this script, in the build folder).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DACYCLIC_PYTHON=ON
cmake --build build -j"$(nproc)"
./build/bin/acyclic info data/robots/hrp2/hrp2.yaml
./build/bin/acyclic plan -o build/hrp2_stairs.plan.json --html build/hrp2_stairs.html
./build/bin/acyclic verify data/problems/hrp2_stairs.yaml build/hrp2_stairs.plan.json
echo "plan: build/hrp2_stairs.plan.json (format: docs/plan-format.md)"
echo "viewer: build/hrp2_stairs.html (open it in any browser, offline)"
echo "python: PYTHONPATH=build/python python3 -c 'import acyclic' (docs/python.md)"
