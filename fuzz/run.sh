#!/usr/bin/env bash
# Runs one libFuzzer target: fuzz/run.sh TARGET RUNS [libFuzzer options...]
#   TARGET  fact_text rules_yaml rules_original scenario urdf komo_specs trajectory planning_domain
#   RUNS    inputs to try (-runs); 0 or "forever" runs until Ctrl+C or a finding
# Builds the target first in a clang tree (RELACT_FUZZ_BUILD_DIR, default build-fuzz: clang-14,
# -DRELACT_FUZZ=ON, Debug so that Eigen's and the library's assertions are on). New inputs go
# to BUILD/fuzz-work/TARGET (the saved seeds in fuzz/corpus/TARGET are read, never written);
# a crashing input is written to BUILD/fuzz-artifacts/TARGET/. Runs under `nice`, one job.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -lt 2 ]; then
  sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
  exit 2
fi
target="$1"
runs="$2"
shift 2
# libFuzzer runs without end for -runs=-1 (its -runs=0 runs no input at all).
{ [ "$runs" = forever ] || [ "$runs" = 0 ]; } && runs=-1
[ -d "$here/fuzz/corpus/$target" ] || { echo "fuzz/run.sh: no target '$target' (no fuzz/corpus/$target)" >&2; exit 2; }
build="${RELACT_FUZZ_BUILD_DIR:-$here/build-fuzz}"
cxx="${RELACT_FUZZ_CXX:-clang++-14}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX="$cxx" cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DRELACT_FUZZ=ON \
    -DRELACT_BUILD_TESTS=OFF -DRELACT_BUILD_BENCHMARKS=OFF >&2
fi
cmake --build "$build" -j"${RELACT_FUZZ_JOBS:-2}" --target "fuzz_$target" >&2
work="$build/fuzz-work/$target"
artifacts="$build/fuzz-artifacts/$target"
mkdir -p "$work" "$artifacts"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/fuzz/lsan.supp}"  # urdfdom's own leak
exec nice -n "${RELACT_FUZZ_NICE:-15}" "$build/bin/fuzz_$target" -runs="$runs" -timeout=20 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" "$@" \
  "$work" "$here/fuzz/corpus/$target"
