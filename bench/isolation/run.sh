#!/usr/bin/env bash
# The cost of isolation (docs/isolation.md), pinned to core 0 (the worker processes too).
# Usage: bench/isolation/run.sh BUILD_DIR [--repeats N]
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR}"; shift
RELACT_WORKER="$build/bin/relact-worker" taskset -c 0 "$build/bin/isolation_bench" "$@"
