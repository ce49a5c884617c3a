#!/usr/bin/env bash
# Runs the world benchmarks pinned to one core and prints the machine they ran on.
# Usage: bench/world/run.sh BUILD_DIR [ROUNDS] [SIMULATED_SECONDS] [THIRD_PARTY_ROBOTS_DIR]
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [ROUNDS] [SECONDS] [THIRD_PARTY_ROBOTS_DIR]}
rounds=${2:-7}
seconds=${3:-5}
here=$(cd "$(dirname "$0")" && pwd)
third_party=${4:-$here/../../../shared/robots}
cmake --build "$build" --target world_bench robots_bench >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "command: taskset -c 0 $build/bin/world_bench $rounds $seconds"
taskset -c 0 "$build/bin/world_bench" "$rounds" "$seconds"
# Robots tried: the shipped ones, and the third-party iiwa with and without meshes when present.
robots=("$here/../../configs/robots/"{planar2,arm7,mobile_manipulator,humanoid}.urdf)
for r in kuka_iiwa kuka_iiwa_meshes; do
  [ -f "$third_party/$r/model.urdf" ] && robots+=("$third_party/$r/model.urdf")
done
echo
echo "command: taskset -c 0 $build/bin/robots_bench 5 <robots>"
taskset -c 0 "$build/bin/robots_bench" 5 "${robots[@]}"
