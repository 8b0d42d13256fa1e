#!/usr/bin/env bash
# Fails (exit 1) when a C++ source is not formatted as .clang-format says. Run by ctest.
# Fix with: scripts/check-format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files -co --exclude-standard -- '*.cpp' '*.hpp' 2>/dev/null || find include src apps tests -name '*.[ch]pp')
if [[ "${1:-}" == "--fix" ]]; then clang-format -i "${files[@]}"; exit 0; fi
clang-format --dry-run -Werror "${files[@]}"
