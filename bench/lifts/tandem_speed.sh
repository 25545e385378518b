#!/usr/bin/env bash
# Speed against real time of the section 5.3 tandem lift (examples/floating_tandem_lift.scn)
# on one core, with the profile `scn run` writes to timing.json (dynamics — the integrator with
# every force —, DEVS and scenario, recording) and the statics' time; then one more run under
# `perf record` (when perf is there and allowed) that splits the run's samples by where they
# fall: hydro (the hydrostatic module: the wetted box), mooring (catenary), wind, contact (the
# support module), the other forces (gravity, damper, wires), the multibody dynamics and
# integrator, DEVS and the scenario, recording.
#   bash bench/lifts/tandem_speed.sh [RUNS] [RECORD]   (defaults: 3 runs, 1 s sampling)
# Uses build/release/cli/scn (or $SCN); prints one line per run, the best speed, the split.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scn="${SCN:-$root/build/release/cli/scn}"
runs="${1:-3}"
record="${2:-1 s}"
example="$root/examples/floating_tandem_lift.scn"
work="$(mktemp -d /tmp/scn-tandem-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
best=0
for i in $(seq 1 "$runs"); do
  taskset -c 0 "$scn" run "$example" -o "$work/out" -q --record "$record" > /dev/null
  line=$(python3 - "$work/out/timing.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
p = t["profile"]
print(f'{t["speed_vs_real_time"]:.1f} scenario {t["scenario_seconds"]:.1f} s wall {t["wall_seconds"]:.3f} s '
      f'statics {t["statics_seconds"]:.3f} s dynamics {p["dynamics_seconds"]:.3f} s '
      f'devs {p["devs_and_scenario_seconds"]:.3f} s recording {p["recording_seconds"]:.3f} s')
PY
)
  echo "run $i: ${line#* } speed ${line%% *}x real time"
  speed=${line%% *}
  best=$(python3 -c "print(max($best, $speed))")
done
echo "floating_tandem_lift: best ${best}x real time (goal >= 100x)"

if ! command -v perf > /dev/null; then echo "perf not found: no split by module"; exit 0; fi
if ! taskset -c 0 perf record -q -F 997 -o "$work/perf.data" -- "$scn" run "$example" -o "$work/out" -q \
     --record "$record" > /dev/null 2> "$work/perf.err"; then
  echo "perf record failed (kernel.perf_event_paranoid?): no split by module"; exit 0
fi
perf report -i "$work/perf.data" --stdio --no-children --sort dso,sym -F overhead,dso,sym 2> /dev/null \
  | python3 -c '
import re, sys
groups = [
    ("hydro (hydrostatic: wetted box)", r"Hydrostatic|marine::(Hull|Wetted|clip|wetted|hull)|[Cc]lip|Polygon|panel"),
    ("mooring (catenary)", r"Mooring|[Cc]atenary|Lumped"),
    ("wind", r"Wind|wind"),
    ("contact (support)", r"Support|support"),
    ("other forces (gravity, damper, wires)", r"Gravity|Damper|Wire|BodyLoad|ForceAccumulator"),
    ("DEVS and scenario", r"devs::|scenario::|Host::|Actor|Guard|Condition"),
    ("recording", r"io::|Recorder|Series|format_number|Csv|csv"),
    ("dynamics and integrator", r"mbd::|solve::|Eigen|World|aba|Articulated|Rk4|integrat"),
]
tot = {g: 0.0 for g, _ in groups}; other = 0.0; seen = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+(.*)$", line)
    if not m: continue
    pct, dso, sym = float(m.group(1)), m.group(2), m.group(3)
    seen += pct
    for g, pat in groups:
        if re.search(pat, sym):
            tot[g] += pct; break
    else:
        other += pct
print("perf split of one run (% of its samples):")
for g, _ in groups: print(f"  {g:40s} {tot[g]:5.1f} %")
label = "other (libc, allocation, unresolved)"
print(f"  {label:40s} {other:5.1f} %")
'
