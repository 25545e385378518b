#!/usr/bin/env bash
# Builds and runs the whole test suite twice: optimised (release preset) and as a Debug build
# with AddressSanitizer + UndefinedBehaviorSanitizer (asan preset). Exits non-zero on the
# first failure.
set -euo pipefail
cd "$(dirname "$0")/.."

# Compiler cache keyed on paths relative to the checkout, so fresh clones reuse it.
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
jobs="${SCN_JOBS:-$(nproc)}"

for preset in release asan; do
  echo "== ${preset}: configure and build"
  start=$(date +%s)
  cmake --preset "$preset" > "build-${preset}.log" 2>&1 || { cat "build-${preset}.log"; exit 1; }
  cmake --build --preset "$preset" -j "$jobs"
  echo "== ${preset}: built in $(( $(date +%s) - start )) s; tests"
  ctest --preset "$preset"
done
rm -f build-release.log build-asan.log
