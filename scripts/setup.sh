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
  libopenmpi-dev openmpi-bin  # scn sweep across the ranks of a cluster (optional at build time)
  nodejs                   # scn report: bundles the page's script (npm packages below)
  chromium                 # tests/report: the report opened in a headless browser
  clang                    # libFuzzer target (scripts/fuzz.sh)
  libassimp-dev            # hull meshes (STL, OBJ) for the hydrostatic module
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# npm comes with some builds of nodejs (which then conflict with Debian's npm package).
command -v npm > /dev/null 2>&1 || dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed" || missing+=(npm)

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "setup: done"
fi

# The report page's npm packages (three.js, uPlot, dagre, esbuild), exactly as locked, into
# cli/report/web/node_modules; the build bundles them into the page (cli/report/CMakeLists.txt).
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/cli/report/web"
if [ ! -f "$web/node_modules/.package-lock.json" ] || [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  echo "setup: npm ci in $web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
else
  echo "setup: report npm packages present"
fi
