#!/usr/bin/env bash
# What recording costs (docs/viewer.md): wall time of lockstep `relact run`s with the recording
# on (--record) and off (--no-record), alternated, pinned to core 0; medians and their ratio.
# Usage: bench/record/run.sh BUILD_DIR [PAIRS]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:?usage: run.sh BUILD_DIR [PAIRS]}"
pairs="${2:-9}"
relact="$build/bin/relact"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# A 20 s arm run (2000 ticks, 2000 joint, frame and object samples) besides the reference
# experiment (KOMO plans, runTrajectory follows for 4 s).
cat > "$work/hold.yaml" <<YAML
name: bench_hold
world:
  robot:
    urdf: $here/configs/robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0], fixed: true }
    - { name: objA, shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }
kernel: { rate_hz: 100, clock: lockstep, timeout: 30 }
facts: ['(Timer){ duration=20 }', '(Control qItself){ target=[0.5, -0.2, 0.3, -1.6, 0, 1.4, 0.8] }']
rules: [{ name: done, if: ["(conv Timer)"], then: ["(finished)"] }]
goal: "(finished)"
YAML

run_once() {  # scenario, on|off -> "wall cpu" seconds (cpu: user + system)
  local args=(--no-record)
  [ "$2" = on ] && args=(--record "$work/run.mcap")
  local TIMEFORMAT='%3R %3U %3S'  # bash's time: getrusage, to the millisecond
  { time taskset -c 0 "$relact" run "$1" --out "$work/out" --quiet --no-watch "${args[@]}" \
      >/dev/null 2>&1; } 2> "$work/time" || true
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$work/time"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

printf "%-14s %9s %9s %7s %9s %9s %7s %9s\n" scenario "wall off" "wall on" ratio \
  "cpu off" "cpu on" ratio "file KiB"
for scenario in "$here/configs/experiment/normal.yaml" "$work/hold.yaml"; do
  off=() on=()
  run_once "$scenario" off >/dev/null  # warm the page cache
  for ((i = 0; i < pairs; ++i)); do
    if ((i % 2)); then on+=("$(run_once "$scenario" on)"); off+=("$(run_once "$scenario" off)")
    else off+=("$(run_once "$scenario" off)"); on+=("$(run_once "$scenario" on)"); fi
  done
  w_off=$(printf "%s\n" "${off[@]}" | cut -d' ' -f1 | median)
  w_on=$(printf "%s\n" "${on[@]}" | cut -d' ' -f1 | median)
  c_off=$(printf "%s\n" "${off[@]}" | cut -d' ' -f2 | median)
  c_on=$(printf "%s\n" "${on[@]}" | cut -d' ' -f2 | median)
  size=$(($(stat -c %s "$work/run.mcap") / 1024))
  printf "%-14s %9.3f %9.3f %7.3f %9.3f %9.3f %7.3f %9d\n" "$(basename "$scenario")" \
    "$w_off" "$w_on" "$(echo "$w_on / $w_off" | bc -l)" \
    "$c_off" "$c_on" "$(echo "$c_on / $c_off" | bc -l)" "$size"
done
