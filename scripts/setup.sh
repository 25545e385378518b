#!/usr/bin/env bash
# Installs every Debian package scn needs. Idempotent: when all are present it
# returns in about a second without touching apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev            # spatial algebra
  libboost-dev             # Spirit X3, DLL (header-only parts)
  libsundials-dev          # CVODE, ARKODE
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libmujoco-dev            # peer in the multibody benchmark
  libcli11-dev             # command line (cli/main.cpp only)
  libspdlog-dev libfmt-dev # compiled logging
  nlohmann-json3-dev       # JSON output
  libhdf5-dev              # large result files
  libassimp-dev            # hull meshes (STL, OBJ) for the hydrostatic module
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
