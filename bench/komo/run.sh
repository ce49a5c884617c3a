#!/bin/sh
# Usage: bench/komo/run.sh BUILD_DIR [runs] [reference]
# Builds bench_komo in BUILD_DIR and runs it pinned to CPU 0 (KOMO and IPOPT alternating,
# medians over the runs); `reference` leaves out the meshed iiwa (its IPOPT runs take minutes).
set -e
BUILD=${1:?usage: run.sh BUILD_DIR [runs] [reference]}
cmake --build "$BUILD" --target bench_komo -j2 >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
echo "command: taskset -c 0 $BUILD/bin/bench_komo ${2:-7} ${3:-}"
taskset -c 0 "$BUILD/bin/bench_komo" "${2:-7}" ${3:-} 2>&1 | grep -v '^\['
