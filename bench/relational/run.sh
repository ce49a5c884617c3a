#!/bin/sh
# Runs the relational benchmarks from an existing build (builds nothing), pinned to one CPU.
# Usage: bench/relational/run.sh BUILD_DIR [relational_bench options, e.g. --repeats 7]
set -eu
build_dir=${1:?usage: $0 BUILD_DIR [options]}
shift
bench="$build_dir/bin/relational_bench"
if [ ! -x "$bench" ]; then
  echo "run.sh: $bench not found; build the target relational_bench first" >&2
  exit 2
fi
if command -v taskset >/dev/null 2>&1; then
  exec taskset -c 0 "$bench" "$@"
fi
exec "$bench" "$@"
