#!/usr/bin/env bash
# Time per step against the number of free objects for this tree and for an earlier commit, in
# one run: the two world_bench binaries alternate round by round on one core; medians. The
# earlier commit is exported with `git archive` to BUILD_DIR/baseline-src and built in
# BUILD_DIR/baseline (once per commit).
# Usage: bench/world/compare.sh BUILD_DIR [BASE_REV] [ROUNDS] [SIMULATED_SECONDS]
set -euo pipefail
build=$(cd "${1:?usage: $0 BUILD_DIR [BASE_REV] [ROUNDS] [SECONDS]}" && pwd)
base=${2:-eb6515f}
rounds=${3:-7}
seconds=${4:-2}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(git -C "$here" rev-parse --show-toplevel)
rev=$(git -C "$repo" rev-parse "$base^{commit}")
src=$build/baseline-src
baseline=$build/baseline
if [ "$(cat "$baseline/relact-rev" 2>/dev/null)" != "$rev" ] || [ ! -x "$baseline/bin/world_bench" ]; then
  echo "building world_bench of $base ($rev) in $baseline ..." >&2
  rm -rf "$src" "$baseline" && mkdir -p "$src"
  git -C "$repo" archive "$rev" | tar -x -C "$src"
  cmake -S "$src" -B "$baseline" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$baseline" -j2 --target world_bench >/dev/null
  echo "$rev" >"$baseline/relact-rev"
fi
cmake --build "$build" --target world_bench >/dev/null
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores," \
     "load average before $(cut -d' ' -f1-3 /proc/loadavg)"
echo "command: bench/world/compare.sh BUILD_DIR $base $rounds $seconds" \
     "(alternating: taskset -c 0 world_bench 1 $seconds free-objects, baseline then this tree)"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((r = 1; r <= rounds; r++)); do
  taskset -c 0 "$baseline/bin/world_bench" 1 "$seconds" free-objects >>"$out/base"
  taskset -c 0 "$build/bin/world_bench" 1 "$seconds" free-objects >>"$out/new"
done
echo "load average after $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$out/base" "$out/new" "$rounds" "$seconds" "$base" <<'PY'
import re, statistics, sys
def rows(path):
    # "  <label>  <wall x> x  <wall us>  <cpu x> x  <cpu us>  <ratio>" per count and round
    table = {}
    for line in open(path):
        m = re.match(r"\s*(\d+|blocks\.yaml \(12\)(?: awake)?)\s+([\d.]+) x\s+([\d.]+)\s+([\d.]+) x\s+([\d.]+)", line)
        if m:
            table.setdefault(m.group(1), []).append((float(m.group(3)), float(m.group(5))))
    return table
base, new = rows(sys.argv[1]), rows(sys.argv[2])
print(f"\nus per 1 ms step, medians of {sys.argv[3]} alternating rounds x {sys.argv[4]} s simulated"
      f" (baseline = {sys.argv[5]}); real-time factor = 1000 / us")
print(f"{'free objects':>24} {'baseline wall':>14} {'new wall':>9} {'base/new':>9}"
      f" {'baseline CPU':>13} {'new CPU':>8} {'base/new':>9} {'new RT factor (wall)':>21}")
# A row only one side prints (a case added since the baseline) is compared with the baseline's
# row of the same scene: "blocks.yaml (12) awake" with its "blocks.yaml (12)".
for label in new:
    ref = label if label in base else label.replace(" awake", "")
    bw = statistics.median(w for w, _ in base[ref]); bc = statistics.median(c for _, c in base[ref])
    nw = statistics.median(w for w, _ in new[label]); nc = statistics.median(c for _, c in new[label])
    print(f"{label:>24} {bw:14.1f} {nw:9.1f} {bw / nw:8.2f}x {bc:13.1f} {nc:8.1f} {bc / nc:8.2f}x"
          f" {1000 / nw:20.1f}x")
PY
