#!/usr/bin/env bash
# Kernel benchmarks, pinned to core 0. Usage: bench/kernel/run.sh BUILD_DIR [--jitter-seconds S]
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR}"; shift
taskset -c 0 "$build/bin/kernel_bench" "$@"
