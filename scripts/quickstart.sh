#!/usr/bin/env bash
# README command (1): installs the Debian packages, builds acyclic in Release and runs the
# CLI on the embedded default problem. Idempotent: re-running rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/bin/acyclic info data/robots/hrp2/hrp2.yaml
