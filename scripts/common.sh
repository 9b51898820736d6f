#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by scripts/demo and scripts/test: install missing Debian packages,
# configure and build corosub into build/.
set -euo pipefail

CSUB_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
CSUB_BUILD=${CSUB_BUILD:-$CSUB_ROOT/build}
CSUB_PACKAGES=(build-essential cmake pkg-config libsundials-dev libsuitesparse-dev
               liblapacke-dev libopenblas-dev libgsl-dev libarpack2-dev libfyaml-dev
               gnuplot-nox libopenmpi-dev openmpi-bin libmumps-seq-dev libmumps-dev
               python3 python3-numpy python3-scipy python3-matplotlib python3-vtk9)

csub_missing_packages() {
  local missing=()
  for p in "${CSUB_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  echo "${missing[@]:-}"
}

# csub_install_dependencies [extra packages...]
csub_install_dependencies() {
  local missing
  missing=$(csub_missing_packages "$@")
  [ -z "$missing" ] && return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "corosub: installing Debian packages: $missing" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    # shellcheck disable=SC2086
    apt-get install -y -qq --no-install-recommends $missing >&2
  else
    echo "corosub: missing Debian packages. Run:" >&2
    echo "  sudo apt-get install --no-install-recommends $missing" >&2
    exit 2
  fi
}

# csub_build [extra cmake args...]
csub_build() {
  cmake -S "$CSUB_ROOT" -B "$CSUB_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >&2
  cmake --build "$CSUB_BUILD" -j"$(nproc)" >&2
}
