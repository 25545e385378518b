#!/usr/bin/env bash
# Speed against real time of a shipped lift on one core, with the profile `scn run` writes to
# timing.json (dynamics — the integrator with every force —, DEVS and scenario, recording) and
# the statics' time; then one more run under `perf record` (when perf is there and allowed)
# that splits the run's samples by where they fall: hydro (the hydrostatic module), mooring
# (catenary), wind, contact (the support module), the other forces (gravity, damper, wires),
# the multibody dynamics and integrator, DEVS and the scenario, recording.
#   bash bench/lifts/lift_speed.sh EXAMPLE [RUNS] [RECORD]   (defaults: 3 runs, 1 s sampling)
#   EXAMPLE: goliath_turnover (section 5.2, goal 200x) or floating_tandem_lift (5.3, goal 100x)
# Uses build/release/cli/scn (or $SCN); prints one line per run, the best speed, the split.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scn="${SCN:-$root/build/release/cli/scn}"
name="${1:?usage: lift_speed.sh goliath_turnover|floating_tandem_lift [RUNS] [RECORD]}"
runs="${2:-3}"
record="${3:-1 s}"
case "$name" in
  goliath_turnover) goal=200 ;;
  floating_tandem_lift) goal=100 ;;
  *) goal="" ;;
esac
example="$root/examples/$name.scn"
[ -f "$example" ] || { echo "lift_speed.sh: no example $example" >&2; exit 2; }
work="$(mktemp -d /tmp/scn-lift-bench.XXXXXX)"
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
echo "$name: best ${best}x real time${goal:+ (goal >= ${goal}x)}"

if ! command -v perf > /dev/null; then echo "perf not found: no split by module"; exit 0; fi
if ! taskset -c 0 perf record -q -F 997 -o "$work/perf.data" -- "$scn" run "$example" -o "$work/out" -q \
     --record "$record" > /dev/null 2> "$work/perf.err"; then
  echo "perf record failed (kernel.perf_event_paranoid?): no split by module"; exit 0
fi
perf report -i "$work/perf.data" --stdio --no-children --sort dso,sym -F overhead,dso,sym 2> /dev/null \
  | python3 -c '
import re, sys
# (group, library or None, symbol pattern): the first that matches takes the sample.
rules = [
    ("mooring (catenary)", "libscn_marine", r"Mooring|[Cc]atenary|Lumped"),
    ("wind", "libscn_marine", r"Wind"),
    ("hydro (hydrostatic)", "libscn_marine", r"."),
    ("contact (support)", "libscn_forces", r"Support"),
    ("other forces (gravity, damper, wires)", None, r"Gravity|Damper|BodyLoad|Wire::|ForceAccumulator|libscn_forces"),
    ("DEVS and scenario", None, r"devs::|scenario::|Host::|Actor|Guard|Condition|libscn_actors"),
    ("recording (samples, verdict)", None, r"io::|Recorder|Series|Verdict|printf|strtod|to_chars|format"),
    ("dynamics and integrator", None, r"mbd::|solve::|Eigen|World"),
]
tot = {g: 0.0 for g, _, _ in rules}; other = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+\[\.\]\s+(.*)$", line)
    if not m: continue
    pct, dso, sym = float(m.group(1)), m.group(2), m.group(3)
    for g, lib, pat in rules:
        if (lib is None or dso.startswith(lib)) and (re.search(pat, sym) or re.search(pat, dso)):
            tot[g] += pct; break
    else:
        other += pct
print("perf split of one run (% of its samples):")
for g, _, _ in rules: print(f"  {g:40s} {tot[g]:5.1f} %")
label = "other (libc, libm, unresolved)"
print(f"  {label:40s} {other:5.1f} %")
'
