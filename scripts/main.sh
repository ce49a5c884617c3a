#!/usr/bin/env bash
# Set-up (packages, configure, build), then the main job: the reference experiment.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RELACT_BUILD_DIR:-$here/build}"
"$here/scripts/setup.sh" "$build" >&2
scenario="${1:-$here/configs/experiment/normal.yaml}"
[ -f "$scenario" ] || scenario="$here/configs/relational/blocks.yaml"
out="$build/out/$(basename "$scenario" .yaml)"
mkdir -p "$out"
echo "relact main job: $scenario (events in $out/events.jsonl)" >&2
status=0
"$build/bin/relact" run "$scenario" --out "$out" --events "$out/events.jsonl" \
  --final-state "$out/final-state.txt" || status=$?
echo "relact main job: the run is recorded in $out/run.mcap; watch it in a browser with:"
echo "  $build/bin/relact view $out/run.mcap"
exit "$status"
