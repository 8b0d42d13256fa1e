#!/usr/bin/env bash
# README command (2): installs the Debian packages, builds and runs the whole test suite
# through ctest in three builds:
#  1. Release (gcc, with the Python module): unit tests (incl. pytest, label python), packaging test,
#     format check, short benchmark runs;
#  2. gcc with AddressSanitizer + UndefinedBehaviorSanitizer (ACYCLIC_SANITIZE, -O1): the unit
#     tests again (no benchmarks, packaging or format check: they ran in 1);
#  3. clang with ASan + UBSan + libFuzzer (ACYCLIC_FUZZ, -O1, libraries and fuzz/ only): a short
#     run of every fuzz target (label `fuzz`, ACYCLIC_FUZZ_SECONDS each, default 60).
# All three are Ninja unity builds (CMAKE_UNITY_BUILD, 8 sources per translation unit) for a
# short cold build; a folder configured before keeps its generator. Idempotent.
# ACYCLIC_BUILD_DIR / ACYCLIC_ASAN_BUILD_DIR / ACYCLIC_FUZZ_BUILD_DIR choose the build folders;
# ACYCLIC_SKIP_SANITIZE=1 skips 2 and 3. Each step prints "run-tests: <step> <seconds> s".
set -euo pipefail
cd "$(dirname "$0")/.."
ACYCLIC_WITH_BROWSER=1 ./scripts/install-deps.sh
jobs="$(nproc)"
step() { echo "run-tests: $1 ${SECONDS} s"; SECONDS=0; }
# Ninja for a new folder (it starts a module's compiles before the modules below are archived);
# an existing folder keeps the generator it was configured with.
generator() { if [[ -f "$1/CMakeCache.txt" ]]; then :; else echo "-GNinja"; fi; }

build="${ACYCLIC_BUILD_DIR:-build}"
SECONDS=0
cmake -S . -B "$build" $(generator "$build") -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DACYCLIC_PYTHON=ON
cmake --build "$build" -j"$jobs"
step "release build"
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900
step "release tests"

if [[ "${ACYCLIC_SKIP_SANITIZE:-0}" != "1" ]]; then
  # Any sanitizer report fails the test (or fuzz run) that triggered it.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  asan="${ACYCLIC_ASAN_BUILD_DIR:-build-asan}"
  cmake -S . -B "$asan" $(generator "$asan") -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    -DACYCLIC_SANITIZE=ON -DACYCLIC_BUILD_BENCHMARKS=OFF -DCMAKE_UNITY_BUILD=ON
  cmake --build "$asan" -j"$jobs"
  step "sanitizer build"
  ctest --test-dir "$asan" --output-on-failure -j"$jobs" --timeout 1800 -LE "packaging|format|bench|python"
  step "sanitizer tests"

  fuzz="${ACYCLIC_FUZZ_BUILD_DIR:-build-fuzz}"
  cmake -S . -B "$fuzz" $(generator "$fuzz") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DACYCLIC_FUZZ=ON -DACYCLIC_BUILD_TESTS=OFF \
    -DACYCLIC_BUILD_BENCHMARKS=OFF -DACYCLIC_FUZZ_SECONDS="${ACYCLIC_FUZZ_SECONDS:-60}" -DCMAKE_UNITY_BUILD=ON
  cmake --build "$fuzz" -j"$jobs" --target acyclic_fuzz_targets
  step "fuzz build"
  ctest --test-dir "$fuzz" --output-on-failure -j"$jobs" -L fuzz
  step "fuzz runs"
fi
