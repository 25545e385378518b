#!/usr/bin/env bash
# Throughput of `scn sweep`: cases per minute with 1 and 2 local processes and with 1 and 2
# MPI ranks, and the overhead per case (process start-up, parsing, writing) against the run.
#   bash bench/sweep/throughput.sh [CASES] [STEP] [ROUNDS]   (defaults: 16 cases, 1 ms rk4 step, 3 rounds)
# Uses build/release/cli/scn; prints one line per configuration and the overhead figures.
# The four configurations run in turn, ROUNDS times, and each keeps its best wall time: on a
# shared machine whose speed drifts over minutes, figures taken one after the other compare
# the drift as much as the configurations.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
scn="${SCN:-$root/build/release/cli/scn}"
cases="${1:-16}"
step="${2:-1 ms}"
rounds="${3:-3}"
work="$(mktemp -d /tmp/scn-sweep-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# One block on one wire, hoisted 1 m: 30 s of scenario (the sweep tests' scenario).
sed "s/step = 10 ms/step = $step/" "$root/tests/sweep/hoist.scn" > "$work/hoist.scn"
grep -q "step = $step" "$work/hoist.scn" || { echo "throughput.sh: no rk4 step in tests/sweep/hoist.scn" >&2; exit 1; }
grid="mass=40:70:${cases}t"

now() { date +%s.%N; }
rate() { awk -v n="$cases" -v t="$1" 'BEGIN { printf "%.1f", 60 * n / t }'; }

echo "scn sweep throughput: $cases cases, rk4 step $step, $(nproc) cores, best of $rounds rounds, load average $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A wall cpu caserun
TIMEFORMAT="%R %U %S"
for round in $(seq "$rounds"); do
  for config in "j1" "j2" "mpi1" "mpi2"; do
    out="$work/$config"
    rm -rf "$out"
    case $config in
      j1) cmd=("$scn" sweep "$work/hoist.scn" -o "$out" -q -j 1 --grid "$grid") ;;
      j2) cmd=("$scn" sweep "$work/hoist.scn" -o "$out" -q -j 2 --grid "$grid") ;;
      mpi1) cmd=(mpirun -np 1 --bind-to none "$scn" sweep "$work/hoist.scn" -o "$out" -q --grid "$grid") ;;
      mpi2) cmd=(mpirun -np 2 --oversubscribe --bind-to none "$scn" sweep "$work/hoist.scn" -o "$out" -q --grid "$grid") ;;
    esac
    { time "${cmd[@]}" > /dev/null; } 2> "$work/time.txt"
    read -r r u s < <(tail -1 "$work/time.txt")
    n=$(ls "$out"/cases/*/case.json | wc -l)
    [ "$n" -eq "$cases" ] || { echo "throughput.sh: $config completed $n of $cases cases" >&2; exit 1; }
    if [ -z "${wall[$config]:-}" ] || awk -v a="$r" -v b="${wall[$config]}" 'BEGIN { exit !(a < b) }'; then
      wall[$config]=$r
      cpu[$config]=$(awk -v u="$u" -v s="$s" 'BEGIN { print u + s }')
      caserun[$config]=$(cat "$out"/cases/*/timing.json | awk -F': ' '/"wall_seconds"/ { s += $2; n++ } END { print s / n }')
    fi
  done
done
for config in "j1" "j2" "mpi1" "mpi2"; do
  printf "  %-5s %7.2f s wall %7s cases/min   %6.2f s CPU   a case's run %.3f s wall (timing.json)\n" "$config" \
    "${wall[$config]}" "$(rate "${wall[$config]}")" "${cpu[$config]}" "${caserun[$config]}"
done
awk -v a="${wall[j1]}" -v b="${wall[j2]}" -v c="${wall[mpi1]}" -v d="${wall[mpi2]}" \
  'BEGIN { printf "  speed-up with 2 (wall): local %.2fx, MPI %.2fx\n", a / b, c / d }'
# Overhead per case. CPU seconds (not disturbed by other load): a `scn run` process that
# simulates 1 ms is the fixed cost (start-up, plug-ins, parsing, compiling, writing); the
# rest of a case's CPU is the run itself. Wall: the sweep's time per case against the runs'
# own wall time (timing.json).
{ time for k in 1 2 3 4 5; do "$scn" run "$work/hoist.scn" -o "$work/single" -q --until "1 ms" > /dev/null; done; } 2> "$work/time.txt"
read -r r u s < <(tail -1 "$work/time.txt")
fixed_cpu=$(awk -v u="$u" -v s="$s" 'BEGIN { print (u + s) / 5 }')
fixed_wall=$(awk -v r="$r" 'BEGIN { print r / 5 }')
run_wall=${caserun[j1]}
awk -v cpu="${cpu[j1]}" -v total="${wall[j1]}" -v n="$cases" -v fc="$fixed_cpu" -v fw="$fixed_wall" -v run="$run_wall" 'BEGIN {
  per = cpu / n
  printf "  CPU per case (-j 1): %.3f s = fixed %.3f s (start-up, plug-ins, parsing, compiling, writing) + run %.3f s: overhead %.0f%%\n", per, fc, per - fc, 100 * fc / per
  printf "  wall per case (-j 1): %.3f s, the run itself (timing.json) %.3f s; a 1 ms scn run process: %.3f s wall\n", total / n, run, fw
}'
