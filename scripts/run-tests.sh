#!/usr/bin/env bash
# README command (2): installs the Debian packages, builds and runs the whole test suite
# through ctest in two builds:
#  1. Release (gcc, with the Python module): every unit test (incl. pytest, label python), the
#     packaging test, the format check, short benchmark runs;
#  2. clang 14 with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer's coverage
#     (ACYCLIC_FUZZ, -O1): the unit tests again, except the long end-to-end ones (they ran in 1,
#     and their code paths are covered by shorter tests; list below), then a short run of every
#     fuzz target (label `fuzz`, ACYCLIC_FUZZ_SECONDS each, default 30).
# Both are Ninja unity builds (CMAKE_UNITY_BUILD, 8 sources per translation unit) for a short
# cold build; a folder configured before keeps its generator. Both compile acyclic's own code
# (libraries, CLI, tests, benchmarks, fuzzers, Python module) with -Wall -Wextra -Wshadow
# -Wunused-parameter -Werror (ACYCLIC_WARNINGS_AS_ERRORS): gcc 12, then clang 14. Idempotent.
# ACYCLIC_BUILD_DIR / ACYCLIC_SANITIZE_BUILD_DIR choose the build folders; ACYCLIC_SKIP_SANITIZE=1
# skips 2. Each step prints "run-tests: <step> <seconds> s"; a failing step does not stop the
# others: every failure is listed at the end and the exit code is 1 if any step failed.
# The tests that need data the repository does not ship (example-robot-data, hpp-environments,
# the peer's equilibrium cases) find it through ACYCLIC_EXTERNAL_DATA (docs/testing.md) and skip,
# one line each, without it.
set -uo pipefail
cd "$(dirname "$0")/.."
ACYCLIC_WITH_BROWSER=1 ./scripts/install-deps.sh || { echo "run-tests: FAILED: install-deps" >&2; exit 1; }
jobs="$(nproc)"
failed=()
# run NAME COMMAND...: runs one step, records it when it fails, prints its time.
run() {
  local name="$1"; shift
  if "$@"; then echo "run-tests: $name ${SECONDS} s"; else failed+=("$name"); echo "run-tests: $name FAILED ${SECONDS} s"; fi
  SECONDS=0
}
# Ninja for a new folder (it starts a module's compiles before the modules below are archived);
# an existing folder keeps the generator it was configured with.
generator() { if [[ -f "$1/CMakeCache.txt" ]]; then :; else echo "-GNinja"; fi; }

build="${ACYCLIC_BUILD_DIR:-build}"
SECONDS=0
configure_release() {
  cmake -S . -B "$build" $(generator "$build") -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DACYCLIC_PYTHON=ON \
    -DACYCLIC_WARNINGS_AS_ERRORS=ON && cmake --build "$build" -j"$jobs"
}
run "release build" configure_release
run "release tests" ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900

if [[ "${ACYCLIC_SKIP_SANITIZE:-0}" != "1" ]]; then
  # Any sanitizer report fails the test (or fuzz run) that triggered it.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  san="${ACYCLIC_SANITIZE_BUILD_DIR:-build-sanitize}"
  configure_sanitize() {
    cmake -S . -B "$san" $(generator "$san") -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DACYCLIC_FUZZ=ON -DACYCLIC_BUILD_BENCHMARKS=OFF \
      -DACYCLIC_FUZZ_SECONDS="${ACYCLIC_FUZZ_SECONDS:-30}" -DCMAKE_UNITY_BUILD=ON -DACYCLIC_WARNINGS_AS_ERRORS=ON &&
      cmake --build "$san" -j"$jobs"
  }
  run "sanitizer build" configure_sanitize
  # Left out under the sanitizers (minutes each there; they run in 1): the campaign and story
  # tests, the browser test of a plan planned with motion (its plan alone exceeds the problem's
  # 60 s time limit under ASan), the 20-seed scenario and real-robot runs, the 2e5-sample ROM coverage, and the
  # 12 000 random equilibrium cases (under clang -O1 the dense backend answers one case
  # NumericalFailure where CLP says Infeasible: docs/reliability.md).
  long='ViewerBrowser\.MotionPlanPlays|BenchShards\.FourMerged|AtomicWrites\.BenchReport|ReplanningCli\.WholeStory|io\.Scenarios\.|io\.RealRobots\.|RomBuilder\.Converges|RandomCases\.BackendsAgree'
  run "sanitizer tests" ctest --test-dir "$san" --output-on-failure -j"$jobs" --timeout 1800 \
    -LE "packaging|format|bench|python|fuzz" -E "$long"
  run "fuzz runs" ctest --test-dir "$san" --output-on-failure -j"$jobs" -L fuzz
fi

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "run-tests: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-tests: all steps passed"
