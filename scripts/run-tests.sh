#!/usr/bin/env bash
# README command (2): installs the Debian packages, builds and runs the whole test suite
# through ctest (unit tests, packaging test, format check, short benchmark runs).
# Idempotent. Set ACYCLIC_BUILD_DIR to use another build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
ACYCLIC_WITH_BROWSER=1 ./scripts/install-deps.sh
build="${ACYCLIC_BUILD_DIR:-build}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900
