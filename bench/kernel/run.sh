#!/usr/bin/env bash
# Kernel benchmarks, pinned to core 0 (docs/realtime.md, bench/kernel/RESULTS.md).
# Usage: bench/kernel/run.sh BUILD_DIR [--repeats N] [--jitter-seconds S] [--jitter-repeats N]
#          [--jitter-modes off,fifo,spin,on,floor (on:US, spin:US)] [--priority P] [--spin-us US] [--jitter-only]
# The realtime modes need root (or CAP_SYS_NICE and CAP_IPC_LOCK) for SCHED_FIFO and mlockall;
# without them the "fifo" and "on" runs measure the normal scheduler (the kernel warns).
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR [kernel_bench options]}"; shift
uptime
taskset -c 0 "$build/bin/kernel_bench" "$@"
uptime
