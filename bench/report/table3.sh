#!/usr/bin/env bash
# Report generation for Table 3 (two-link arm, 5 h at 0.1 s: 173 000 samples): the time of
# `scn report`, the size of the page, the time the page takes to draw in headless Chromium,
# and the VTK series. Usage: bash bench/report/table3.sh [build dir] (default build/release).
set -euo pipefail
build=${1:-build/release}
scn=$build/cli/scn
out=${TMPDIR:-/tmp}/scn-bench-report
rm -rf "$out" && mkdir -p "$out"
"$scn" run examples/two_link_arm.scn -o "$out/r" -q > /dev/null
echo "samples: $(($(wc -l < "$out/r/timeseries.csv") - 1)), timeseries.csv $(du -h "$out/r/timeseries.csv" | cut -f1), events.jsonl $(du -h "$out/r/events.jsonl" | cut -f1)"
for i in 1 2 3; do
  /usr/bin/time -f "scn report: %e s wall, %U s user, %M KiB max RSS" \
    "$scn" report "$out/r" --scenario examples/two_link_arm.scn -o "$out/table3.html" > /dev/null
done
echo "page: $(stat -c %s "$out/table3.html") bytes"
/usr/bin/time -f "scn report --vtk (500 frames): %e s wall" \
  "$scn" report "$out/r" --scenario examples/two_link_arm.scn -o "$out/table3.html" --vtk "$out/vtk" > /dev/null
echo "vtk: $(ls "$out/vtk" | wc -l) files, $(du -sh "$out/vtk" | cut -f1)"
if command -v chromium > /dev/null; then
  chromium --headless --no-sandbox --enable-unsafe-swiftshader --use-angle=swiftshader --window-size=1400,1300 \
    --virtual-time-budget=8000 --user-data-dir="$out/profile" --dump-dom "file://$out/table3.html#selftest" 2> /dev/null |
    grep -o '"render_ms":[0-9.]*' || true
fi
