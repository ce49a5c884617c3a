# Reference experiment (SPEC §9), KOMO cannot solve: the target is out of reach
# (../komo/unreachable.yaml asks for a point 3 m from the base, the arm reaches ~1.3 m).
# Expected: (error KOMO); exit 1.
name: experiment_unreachable
world:
  robot:
    urdf: ../robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    # SPEC §8's table is [1.2, 0.8, 0.05] at [0.5, 0, 0]: it would cut through the arm's base
    # (link0's collision cylinder, radius 0.1, at the origin), which no plan can leave, so KOMO
    # would report the start as infeasible. This table has the same top and far edge and starts
    # at x = 0.3, clear of the base.
    - { name: table,    shape: box,    size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0],   fixed: true }
    - { name: objA,     shape: sphere, radius: 0.03,           pos: [0.55, 0.25, 0.055] }
    - { name: obstacle, shape: box,    size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], fixed: true }
# The failing solve runs all its iterations: some seconds under a sanitizer, longer than the
# default worker_wait (5 s), so simulated time waits for it up to 60 s.
kernel: { rate_hz: 100, clock: lockstep, timeout: 30, worker_wait: 60 }
facts:
  - '(KOMO){ specs="../komo/unreachable.yaml" }'
rules:
  - { name: run_after_plan, if: ["(conv KOMO)"], then: ["(KOMO)!", "(runTrajectory)"] }
goal: "(conv runTrajectory)"
fail: ["(fileerr KOMO)", "(error KOMO)", "(fileerr runTrajectory)", "(moveerr runTrajectory)",
       "(error runTrajectory)"]
