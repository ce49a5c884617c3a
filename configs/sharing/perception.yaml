# Two kernels, one task (docs/sharing.md): this "perception" kernel sees the cell through its
# simulated ObjectDetector and shares what it sees; planner.yaml, another process, reaches for it.
# Run both (in two terminals, or with & as docs/sharing.md shows); each ends when the planner
# reports (reached objA).
name: perception
world:
  objects:
    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0], fixed: true }
    - { name: objA,  shape: box, size: [0.06, 0.06, 0.06], pos: [0.6, 0.25, 0.055] }
kernel: { rate_hz: 100, clock: realtime, timeout: 60 }
share:
  domain: 7
  name: perception
  publish: ["(pose _)", "(on _ _)"]
  subscribe: ["(reached _)"]
  lease: 2
facts:
  - '(ObjectDetector){ rate=10 noise=0.002 seed=1 objects="objA table" }'
goal: "(reached objA)"
fail: ["(error ObjectDetector)", "(error share)"]
