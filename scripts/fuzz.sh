#!/usr/bin/env bash
# Fuzzes the language front end (parse, resolve, checks, plan) with libFuzzer under ASan and
# UBSan for the given number of seconds (default 60), one job. Seeds: every .scn file of
# examples/, stdlib/ and tests/; dictionary: fuzz/scn.dict. New inputs collect in
# build/fuzz/corpus; a crash, leak or timeout is written to build/fuzz/findings/ and the
# script exits non-zero. Turn each finding into a test file under tests/dsl/fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1

cmake --preset fuzz > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build --preset fuzz -j "${SCN_JOBS:-2}" --target scn_fuzz >> build-fuzz.log 2>&1 ||
  { tail -50 build-fuzz.log; exit 1; }
rm -f build-fuzz.log

out=build/fuzz
mkdir -p "$out/corpus" "$out/seeds" "$out/findings"
find examples stdlib tests -name '*.scn' -print0 |
  while IFS= read -r -d '' f; do cp "$f" "$out/seeds/$(echo "$f" | tr '/' '_')"; done

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# -timeout: a real hang never ends; 30 s keeps a machine busy with other builds from reporting
# an ordinary input as one (each input takes well under a second).
"$out/fuzz/scn_fuzz" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -max_len=8192 \
  -dict=fuzz/scn.dict -artifact_prefix="$out/findings/" -print_final_stats=1 \
  "$out/corpus" "$out/seeds"
