#!/usr/bin/env bash
# Installs relact to a temporary prefix, builds a plugin outside the source tree with
# find_package(relact) + relact_add_activity, and runs a scenario that uses it together with a
# bundled plugin found by the installed relact on its own.
set -euo pipefail
build_dir="$1"; source_dir="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cp -r "$source_dir/tests/install/external_plugin" "$work/plugin-src"
cmake -S "$work/plugin-src" -B "$work/plugin-build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/plugin-build" > "$work/build.log"
"$work/prefix/bin/relact" plugins --plugin-path "$work/plugin-build" | tee "$work/plugins.txt"
grep -q "^Timer .*$work/prefix/lib/relact/plugins/Timer.so" "$work/plugins.txt"
grep -q "^Greeter .*$work/plugin-build/Greeter.so" "$work/plugins.txt"
"$work/prefix/bin/relact" run "$work/plugin-src/greet.yaml" --plugin-path "$work/plugin-build" \
  --final-state "$work/final.txt"
grep -qx "(greeted relact)" "$work/final.txt"
test -f "$work/prefix/include/relact/sdk.h"
test -f "$work/prefix/lib/cmake/relact/relactConfig.cmake"
echo "install test: OK"
