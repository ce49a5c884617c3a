#!/usr/bin/env bash
# The cost of isolation (docs/isolation.md), on cores 0 and 1 (the worker processes too: the fast path needs two).
# Usage: bench/isolation/run.sh BUILD_DIR [--repeats N] [--spin-us US]
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR}"; shift
RELACT_WORKER="$build/bin/relact-worker" taskset -c 0,1 "$build/bin/isolation_bench" "$@"
