#!/usr/bin/env bash
# Runs the planning benchmark pinned to one core and prints the machine it ran on.
# Usage: bench/planning/run.sh BUILD_DIR [EPISODES] [BUDGET...]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [EPISODES] [BUDGET...]}
shift
episodes=${1:-200}
[ $# -gt 0 ] && shift
cmake --build "$build" --target planning_bench >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "command: taskset -c 0 $build/bin/planning_bench <source>/configs/planning/assembly.g $episodes $*"
taskset -c 0 "$build/bin/planning_bench" "$(dirname "$0")/../../configs/planning/assembly.g" "$episodes" "$@"
