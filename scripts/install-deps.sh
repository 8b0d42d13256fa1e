#!/usr/bin/env bash
# Installs exactly the Debian 12 packages acyclic needs to build, test and view plans
# (clang + libclang-rt-14-dev: the sanitizer and libFuzzer build of scripts/run-tests.sh;
# ninja-build: its build tool; python3-dev, pybind11, numpy, pytest: the Python module, ACYCLIC_PYTHON,
# docs/python.md).
# Idempotent: packages already present are left alone; apt-get update runs only when a
# package is missing. Must run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev libfcl-dev libccd-dev liboctomap-dev liburdfdom-dev libompl-dev
  libassimp-dev libqhull-dev coinor-libclp-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libboost-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  clang-format libjs-three
  clang libclang-rt-14-dev
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest
)
# Optional extras (viewer test in a real browser); installed when ACYCLIC_WITH_BROWSER=1.
if [[ "${ACYCLIC_WITH_BROWSER:-0}" == "1" ]]; then
  PACKAGES+=(chromium imagemagick)
fi
# Optional: the plots of scripts/reproduce-results.sh (docs/results.md); ACYCLIC_WITH_RESULTS=1.
if [[ "${ACYCLIC_WITH_RESULTS:-0}" == "1" ]]; then
  PACKAGES+=(python3-matplotlib)
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# On a fresh machine an automatic apt run (unattended-upgrades, cloud-init) often holds the
# dpkg lock: wait for it (up to ACYCLIC_APT_LOCK_TIMEOUT s, default 600) instead of failing.
LOCK_TIMEOUT="${ACYCLIC_APT_LOCK_TIMEOUT:-600}"
$SUDO apt-get -o DPkg::Lock::Timeout="$LOCK_TIMEOUT" update -qq
$SUDO apt-get -o DPkg::Lock::Timeout="$LOCK_TIMEOUT" install -y -qq --no-install-recommends "${missing[@]}"
