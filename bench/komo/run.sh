#!/bin/sh
# Usage: bench/komo/run.sh BUILD_DIR [runs] [reference] [komo]
# Builds bench_komo in BUILD_DIR and runs it pinned to CPU 0 (KOMO and IPOPT alternating,
# medians over the runs); `reference` leaves out the meshed iiwa (its IPOPT runs take minutes);
# `komo` leaves out IPOPT (for profiling KOMO alone).
set -e
BUILD=${1:?usage: run.sh BUILD_DIR [runs] [reference] [komo]}
RUNS=${2:-7}
shift
[ $# -gt 0 ] && shift
cmake --build "$BUILD" --target bench_komo -j2 >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
echo "command: taskset -c 0 $BUILD/bin/bench_komo $RUNS $*"
taskset -c 0 "$BUILD/bin/bench_komo" "$RUNS" "$@" 2>&1 | grep -v '^\['
