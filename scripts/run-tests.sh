#!/usr/bin/env bash
# README command (2): installs the Debian packages, builds and runs the whole test suite
# through ctest, twice:
#  1. Release (gcc): unit tests, packaging test, format check, short benchmark runs;
#  2. clang with AddressSanitizer + UndefinedBehaviorSanitizer (-O1) and libFuzzer coverage
#     (ACYCLIC_FUZZ): the same unit tests under the sanitizers, plus a short run of every fuzz
#     target (label `fuzz`, ACYCLIC_FUZZ_SECONDS each, default 60). No benchmarks, packaging or
#     format check there (run in 1).
# Idempotent. ACYCLIC_BUILD_DIR / ACYCLIC_ASAN_BUILD_DIR choose the build folders,
# ACYCLIC_SKIP_SANITIZE=1 skips step 2.
set -euo pipefail
cd "$(dirname "$0")/.."
ACYCLIC_WITH_BROWSER=1 ./scripts/install-deps.sh
jobs="$(nproc)"

build="${ACYCLIC_BUILD_DIR:-build}"
SECONDS=0
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$jobs"
echo "run-tests: release build ${SECONDS} s"
SECONDS=0
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900
echo "run-tests: release tests ${SECONDS} s"

if [[ "${ACYCLIC_SKIP_SANITIZE:-0}" != "1" ]]; then
  asan="${ACYCLIC_ASAN_BUILD_DIR:-build-asan}"
  SECONDS=0
  cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DACYCLIC_FUZZ=ON \
    -DACYCLIC_BUILD_BENCHMARKS=OFF -DACYCLIC_FUZZ_SECONDS="${ACYCLIC_FUZZ_SECONDS:-60}"
  cmake --build "$asan" -j"$jobs"
  echo "run-tests: sanitizer build ${SECONDS} s"
  SECONDS=0
  # Any sanitizer report fails the test that triggered it (halt on the first error).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  ctest --test-dir "$asan" --output-on-failure -j"$jobs" --timeout 1800 -LE "packaging|format|bench"
  echo "run-tests: sanitizer tests + fuzz ${SECONDS} s"
fi
