#!/usr/bin/env bash
# Set-up (packages, configure, build), then every test; then a subset under ASan + UBSan
# and the fuzz targets' smoke runs (scripts/sanitize.sh; RELACT_SANITIZE=0 skips both).
# Output ends with the last stage's ctest summary.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RELACT_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" "$build"
ctest --test-dir "$build" --output-on-failure -j2 --timeout 900
if [ "${RELACT_SANITIZE:-1}" != 0 ]; then
  # CI's 45 minutes on 2 cores hold a cold ASan build of the parsers, the relational machine and
  # the world with their suites, not the whole tree (README, fuzz/RESULTS.md); the whole suite
  # under ASan is `scripts/sanitize.sh asan`.
  RELACT_SANITIZE_TARGETS="relational_tests world_tests fuzz_replay_tests fuzz_regression_tests" \
    "$here/scripts/sanitize.sh" asan -R '^(relational\.engine|world\..*|fuzz\.(replay|regressions))$'
  if command -v "${RELACT_FUZZ_CXX:-clang++-14}" >/dev/null; then
    "$here/scripts/sanitize.sh" fuzz
  fi
fi
