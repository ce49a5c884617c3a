#!/usr/bin/env bash
# Installs relact to a temporary prefix, then, outside the source tree and against that prefix
# only:
#  1. builds a plugin with find_package(relact) + relact_add_activity and runs a scenario that
#     uses it together with a bundled plugin found by the installed relact on its own; its suite
#     on the installed relact::testing loads the installation's bundled plugins too;
#  2. runs the "Start from the template" commands of docs/writing-an-activity.md: the installed
#     `relact new-activity` makes a plain and a threaded plugin, each builds with
#     find_package(relact), passes its doctest suite and reaches its scenario's goal.
set -euo pipefail
build_dir="$1"; source_dir="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
unset RELACT_PLUGIN_PATH RELACT_TEMPLATE_DIR
if command -v ccache > /dev/null; then export CMAKE_CXX_COMPILER_LAUNCHER=ccache; fi
export CMAKE_BUILD_PARALLEL_LEVEL=2
prefix="$work/prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/include/relact/sdk.h"
test -f "$prefix/include/relact/testing/Harness.h"
test -f "$prefix/lib/cmake/relact/relactConfig.cmake"
test -f "$prefix/share/relact/templates/common/CMakeLists.txt"

# 1. The hand-written external plugin.
cp -r "$source_dir/tests/install/external_plugin" "$work/plugin-src"
cmake -S "$work/plugin-src" -B "$work/plugin-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/plugin-build" > "$work/build.log"
"$prefix/bin/relact" plugins --plugin-path "$work/plugin-build" | tee "$work/plugins.txt"
grep -q "^Timer .*$prefix/lib/relact/plugins/Timer.so" "$work/plugins.txt"
grep -q "^Greeter .*$work/plugin-build/Greeter.so" "$work/plugins.txt"
"$prefix/bin/relact" run "$work/plugin-src/greet.yaml" --plugin-path "$work/plugin-build" \
  --final-state "$work/final.txt"
grep -qx "(greeted relact)" "$work/final.txt"
# The same with the external plugin in the installed relact-worker (docs/isolation.md).
"$prefix/bin/relact" run "$work/plugin-src/greet.yaml" --plugin-path "$work/plugin-build" \
  --isolate-all --final-state "$work/final-isolated.txt"
grep -qx "(greeted relact)" "$work/final-isolated.txt"
ctest --test-dir "$work/plugin-build" --output-on-failure | tee "$work/ctest.txt"
# relact_add_activity_tests(... ISOLATED) from the installed package: the suite in relact-worker.
grep -q "plugin.Greeter.isolated .*Passed" "$work/ctest.txt"

# 2. The documented template commands, with the installed relact first on PATH.
docs="$source_dir/docs/writing-an-activity.md"
awk '/^## Start from the template/ {in_section = 1; next}
     /^## / {in_section = 0}
     in_section && /^```sh$/ {in_block = 1; next}
     in_block && /^```$/ {in_block = 0; next}
     in_block {print}' "$docs" > "$work/template-commands.sh"
grep -q "relact new-activity .* --threaded" "$work/template-commands.sh" \
  || { echo "FAIL: $docs: no threaded example in 'Start from the template'"; exit 1; }
mkdir "$work/docs"
(cd "$work/docs" && PATH="$prefix/bin:$PATH" RELACT_PREFIX="$prefix" \
  bash -euxo pipefail "$work/template-commands.sh")
test -f "$work/docs/Blink/build/Blink.so" && test -f "$work/docs/work/Crunch/build/Crunch.so"

# The installed command refuses, too.
rc=0; "$prefix/bin/relact" new-activity Blink --dir "$work/docs/Blink" 2> "$work/refusal.txt" || rc=$?
[ "$rc" -eq 2 ] && grep -q "already exists" "$work/refusal.txt"
echo "install test: OK; the generated threaded suite once more:"
"$work/docs/work/Crunch/build/Crunch_tests"
