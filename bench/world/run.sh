#!/usr/bin/env bash
# Runs the world benchmark pinned to one core and prints the machine it ran on.
# Usage: bench/world/run.sh BUILD_DIR [ROUNDS] [SIMULATED_SECONDS]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [ROUNDS] [SECONDS]}
rounds=${2:-7}
seconds=${3:-5}
cmake --build "$build" --target world_bench >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "command: taskset -c 0 $build/bin/world_bench $rounds $seconds"
taskset -c 0 "$build/bin/world_bench" "$rounds" "$seconds"
