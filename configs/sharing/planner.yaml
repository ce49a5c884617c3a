# Two kernels, one task (docs/sharing.md): this "planner" kernel has the arm and no sensor. It
# reaches for an object once the perception kernel (perception.yaml) reports it on the table,
# stops when that report goes away (the perception kernel stopped or lost it), and shares
# (reached X) when the hand is above it.
name: planner
world:
  robot:
    urdf: ../robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0], fixed: true }
    - { name: objA,  shape: box, size: [0.06, 0.06, 0.06], pos: [0.6, 0.25, 0.055] }
kernel: { rate_hz: 100, clock: realtime, timeout: 60 }
share:
  domain: 7
  name: planner
  publish: ["(reached _)"]
  subscribe: ["(pose _)", "(on _ _)"]
  lease: 2
rules:
  - name: reach_what_is_seen_on_the_table
    vars: [X]
    if:   ["(pose X)", "(on X table)", "(reached X)!"]
    then: ['(Control pos endeff X){ offset=[0, 0, 0.1] tol=.02 }']
  - name: stop_when_it_is_no_longer_seen
    vars: [X]
    if:   ["(Control pos endeff X)", "(on X table)!"]
    then: ["(Control pos endeff X)!"]
  - name: reached
    vars: [X]
    if:   ["(conv Control pos endeff X)"]
    then: ["(reached X)"]
goal: "(reached objA)"
fail: ["(moveerr Control pos endeff objA)", "(error Control pos endeff objA)", "(error share)"]
