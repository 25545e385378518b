#!/usr/bin/env bash
# Speed against real time of the section 5.2 turnover (examples/goliath_turnover.scn) on one
# core, with the profile `scn run` writes to timing.json (dynamics — the integrator with
# every force, contact included —, DEVS and scenario, recording) and the statics' time.
#   bash bench/lifts/turnover_speed.sh [RUNS] [RECORD]   (defaults: 3 runs, 1 s sampling)
# Uses build/release/cli/scn (or $SCN); prints one line per run and the best speed.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scn="${SCN:-$root/build/release/cli/scn}"
runs="${1:-3}"
record="${2:-1 s}"
work="$(mktemp -d /tmp/scn-lifts-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
best=0
for i in $(seq 1 "$runs"); do
  taskset -c 0 "$scn" run "$root/examples/goliath_turnover.scn" -o "$work/out" -q --record "$record" > /dev/null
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
echo "goliath_turnover: best ${best}x real time (goal >= 200x)"
