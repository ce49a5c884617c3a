#!/usr/bin/env bash
# `relact new-activity` in the build tree: every refusal exits 2 with its message and creates
# nothing; the plain and the threaded plugin it generates build as if they sat under plugins/ in
# this source tree (tests/templates/in_tree_wrapper, against the build tree's package), their
# doctest suites pass, and `relact run` reaches the goal of each generated scenario.
set -euo pipefail
relact="$(realpath "$1")"; build_dir="$(realpath "$2")"; wrapper="$(realpath "$3")"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
if command -v ccache > /dev/null; then export CMAKE_CXX_COMPILER_LAUNCHER=ccache; fi
export CMAKE_BUILD_PARALLEL_LEVEL=2

# expect_refusal MESSAGE ARGS...: new-activity ARGS exits 2 and says MESSAGE on stderr.
expect_refusal() {
  local message="$1"; shift
  local rc=0
  "$relact" new-activity "$@" > out.txt 2> err.txt || rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL: 'relact new-activity $*' exited $rc, not 2"; cat out.txt err.txt; exit 1
  fi
  if ! grep -qF -- "$message" err.txt; then
    echo "FAIL: 'relact new-activity $*' did not say: $message"; cat err.txt; exit 1
  fi
  echo "refused as expected: new-activity $* -> $(head -1 err.txt)"
}
expect_refusal "'9lives' is not a C++ identifier" 9lives
expect_refusal "'my-activity' is not a C++ identifier" my-activity
expect_refusal "'class' is a C++ keyword" class
expect_refusal "'conv' is a state name" conv
expect_refusal "'s243' is a state name" s243
expect_refusal "'_Hidden' is reserved in C++" _Hidden
expect_refusal "'test' is a target name CMake reserves" test
expect_refusal "'log' is a name the generated code uses itself" log
expect_refusal "'terms' is a name the generated code uses itself" terms --threaded
expect_refusal "'Timer' is a bundled activity type" Timer
expect_refusal "needs exactly one NAME" One Two
expect_refusal "needs exactly one NAME"
mkdir Taken; touch Taken/keep
expect_refusal "Taken: already exists" Taken
test -f Taken/keep && [ "$(ls Taken)" = keep ]
RELACT_TEMPLATE_DIR="$work/none" expect_refusal "$work/none: no such folder (from RELACT_TEMPLATE_DIR)" Fine
mkdir -p broken/common broken/plain
printf 'int x;\nint @NAME@ = @OOPS@;\n' > broken/plain/@NAME@.cpp
RELACT_TEMPLATE_DIR="$work/broken" expect_refusal \
  "$work/broken/plain/@NAME@.cpp:2:14: unknown placeholder @OOPS@" Fine
RELACT_TEMPLATE_DIR="$work/broken" expect_refusal "$work/broken/threaded: the template folder is missing" \
  Fine --threaded
test ! -e Fine

"$relact" new-activity Plain --dir plugins/Plain | tee created.txt
# The printed run command works as printed: its first word is this relact, by name on PATH or
# by its full path.
printed="$(awk '$2 == "run" && $3 == "plugins/Plain/Plain.yaml" {print $1}' created.txt)"
[ -n "$printed" ] && [ "$(realpath "$(command -v "$printed")")" = "$relact" ] \
  || { echo "FAIL: new-activity printed '$printed' as the relact command"; exit 1; }
"$relact" new-activity Spin --threaded --dir plugins/Spin
if grep -rn '@[A-Z_]*@' plugins; then echo "FAIL: placeholders left in the generated files"; exit 1; fi
test -f plugins/Plain/Plain.cpp && test -f plugins/Spin/tests/SpinTests.cpp
grep -q "struct Spin : relact::ThreadedActivity" plugins/Spin/Spin.cpp

cmake -S "$wrapper" -B wrapper-build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$build_dir" \
  -DPLUGINS_DIR="$work/plugins" -DGENERATED_PLUGINS="Plain;Spin" > configure.log \
  || { cat configure.log; exit 1; }
cmake --build wrapper-build > build.log || { cat build.log; exit 1; }
ctest --test-dir wrapper-build --output-on-failure | tee ctest.txt
grep -q "plugin.Plain .*Passed" ctest.txt && grep -q "plugin.Spin .*Passed" ctest.txt
# Both suites once more with the activities in relact-worker processes (docs/isolation.md): the
# .isolated twins relact_add_activity_tests(... ISOLATED) registers.
grep -q "plugin.Plain.isolated .*Passed" ctest.txt && grep -q "plugin.Spin.isolated .*Passed" ctest.txt

plugins_out="wrapper-build/lib/relact/plugins"
"$relact" run plugins/Plain/Plain.yaml --plugin-path "$plugins_out" --final-state plain.txt
grep -qx "(conv Plain)" plain.txt
"$relact" run plugins/Spin/Spin.yaml --plugin-path "$plugins_out" --final-state spin.txt
grep -qx "(conv Spin)" spin.txt && grep -q "^(result Spin){ value=1.64493" spin.txt
echo "template test: OK; the generated threaded suite once more:"
wrapper-build/plugins/Spin/Spin_tests
