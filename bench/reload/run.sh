#!/usr/bin/env bash
# Hot-reload benchmarks, pinned to core 0 (the reloader thread shares the core with the spinner:
# the worst case for the pause). Usage: bench/reload/run.sh BUILD_DIR [REPEATS]
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR [REPEATS]}"
taskset -c 0 "$build/bin/reload_bench" "${2:-5}"
