# Reference experiment (SPEC §9), Ctrl+C while KOMO runs: the normal variant with a slow plan
# (komo_slow.yaml, T = 3000, a few seconds of solving). A Ctrl+C during the solve stops KOMO
# within one iteration: (abort KOMO). (abort KOMO) is not a fail fact: the kernel keeps running
# so that a strategy (or a person at `relact shell`) can react; a second Ctrl+C within 2 s
# quits with exit code 130. Run it by hand and press Ctrl+C, or see tests/experiment.
# Expected: (running KOMO), (abort KOMO), no trajectory file; exit 130 after a second Ctrl+C.
name: experiment_interrupt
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
kernel: { rate_hz: 100, clock: lockstep, timeout: 30 }
facts:
  - '(KOMO){ specs="komo_slow.yaml" }'
rules:
  - { name: run_after_plan, if: ["(conv KOMO)"], then: ["(KOMO)!", "(runTrajectory)"] }
goal: "(conv runTrajectory)"
fail: ["(fileerr KOMO)", "(error KOMO)", "(fileerr runTrajectory)", "(moveerr runTrajectory)",
       "(error runTrajectory)"]
