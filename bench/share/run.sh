#!/usr/bin/env bash
# Fact sharing over loopback (docs/sharing.md), pinned to core 0: kernel-to-kernel latency
# (p50, p99) and throughput at 100 Hz and 1 kHz ticks, alternated in each repeat with Cyclone's
# own round trip for a sample of the same size (dds_pingpong). Medians over the repeats.
# Usage: bench/share/run.sh BUILD_DIR [REPEATS]
set -euo pipefail
build="${1:?usage: run.sh BUILD_DIR [REPEATS]}"
repeats="${2:-5}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat > "$work/cyclonedds.xml" <<'XML'
<CycloneDDS><Domain Id="any"><General>
  <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
  <AllowMulticast>false</AllowMulticast></General>
  <Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
  <Peers><Peer address="127.0.0.1"/></Peers></Discovery>
</Domain></CycloneDDS>
XML
export CYCLONEDDS_URI="file://$work/cyclonedds.xml"
export RELACT_SHARE_PARTITION="relact-bench-$$"
for i in $(seq "$repeats"); do
  taskset -c 0 "$build/bin/dds_pingpong" 1000 | sed 's/^/dds /' >> "$work/results"
  for rate in 100 1000; do
    taskset -c 0 "$build/bin/share_bench" --rate "$rate" --pings 300 --items 5000 \
      | sed "s/^/kernel$rate /" >> "$work/results"
  done
done
python3 - "$work/results" "$repeats" <<'PY'
import json, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    kind, data = line.split(" ", 1)
    rows.setdefault(kind, []).append(json.loads(data))
med = lambda kind, key: statistics.median(r[key] for r in rows[kind])
print(f"medians of {sys.argv[2]} alternating repeats, loopback, pinned to core 0")
print(f"plain DDS sample (dds_pingpong): round trip p50 {med('dds','rtt_p50_us'):.0f} us, "
      f"p99 {med('dds','rtt_p99_us'):.0f} us; one way ~ {med('dds','rtt_p50_us')/2:.0f} us")
for rate in (100, 1000):
    k = f"kernel{rate}"
    print(f"kernel to kernel at {rate} Hz: latency p50 {med(k,'latency_p50_us')/1000:.2f} ms, "
          f"p99 {med(k,'latency_p99_us')/1000:.2f} ms, throughput {med(k,'facts_per_s'):.0f} facts/s; "
          f"p50 / DDS one way = {med(k,'latency_p50_us')/(med('dds','rtt_p50_us')/2):.0f}x")
PY
