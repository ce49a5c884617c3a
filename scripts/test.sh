#!/usr/bin/env bash
# Set-up (packages, configure, build), then every test; then the same suite under ASan + UBSan
# and the fuzz targets' smoke runs (scripts/sanitize.sh; RELACT_SANITIZE=0 skips both).
# Output ends with the last stage's ctest summary.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RELACT_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" "$build"
ctest --test-dir "$build" --output-on-failure -j2 --timeout 900
if [ "${RELACT_SANITIZE:-1}" != 0 ]; then
  "$here/scripts/sanitize.sh" asan
  if command -v "${RELACT_FUZZ_CXX:-clang++-14}" >/dev/null; then
    "$here/scripts/sanitize.sh" fuzz
  fi
fi
