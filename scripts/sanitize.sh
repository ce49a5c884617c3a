#!/usr/bin/env bash
# The test suite under a sanitizer, one command each (README "Building by hand, sanitizers"):
#   scripts/sanitize.sh asan [CTEST_ARGS...]   AddressSanitizer + UBSan (GCC), tree build-asan
#   scripts/sanitize.sh tsan [CTEST_ARGS...]   ThreadSanitizer (GCC), tree build-tsan
#   scripts/sanitize.sh fuzz [CTEST_ARGS...]   the fuzz targets' smoke runs (clang-14), build-fuzz
# Configures the tree if needed, builds it, runs ctest with the sanitizer set to stop at the
# first report (a report fails the test that caused it). RELACT_SANITIZE_BUILD_DIR overrides the
# tree; extra ctest arguments (e.g. -R kernel, -E python) pass through; RELACT_SANITIZE_TARGETS
# builds only the named targets.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="${1:-}"
[ $# -gt 0 ] && shift
jobs="$(nproc)"
case "$kind" in
  asan)
    build="${RELACT_SANITIZE_BUILD_DIR:-$here/build-asan}"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRELACT_ASAN=ON \
      -DRELACT_BUILD_BENCHMARKS=OFF ${RELACT_CMAKE_ARGS:-}
    export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0}"
    export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
    # urdfdom's own leak; no statistics of used suppressions on stderr (tests compare stderr).
    export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/fuzz/lsan.supp:print_suppressions=0}"
    ;;
  tsan)
    build="${RELACT_SANITIZE_BUILD_DIR:-$here/build-tsan}"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRELACT_TSAN=ON \
      -DRELACT_BUILD_BENCHMARKS=OFF ${RELACT_CMAKE_ARGS:-}
    # Cyclone DDS (Debian's, not instrumented) races with itself as TSan sees it: suppressed for
    # libddsc frames only (tests/share/tsan.supp says why), in every suite that shares facts.
    export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$here/tests/share/tsan.supp}"
    ;;
  fuzz)
    build="${RELACT_SANITIZE_BUILD_DIR:-$here/build-fuzz}"
    CXX="${RELACT_FUZZ_CXX:-clang++-14}" cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Debug \
      -DRELACT_FUZZ=ON -DRELACT_BUILD_TESTS=OFF -DRELACT_BUILD_BENCHMARKS=OFF
    cmake --build "$build" -j"$jobs" --target fuzz_all
    exec ctest --test-dir "$build" -L fuzz --output-on-failure -j2 --timeout 900 "$@"
    ;;
  *)
    sed -n '2,8p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
# RELACT_SANITIZE_TARGETS limits the build to some targets (CI's subset, scripts/test.sh).
cmake --build "$build" -j"$jobs" ${RELACT_SANITIZE_TARGETS:+--target $RELACT_SANITIZE_TARGETS}
exec ctest --test-dir "$build" --output-on-failure -j2 --timeout 900 "$@"
