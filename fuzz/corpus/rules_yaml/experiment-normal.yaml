# Reference experiment (SPEC §9), normal variant: KOMO plans a reach for objA around the
# obstacle from the robot's current configuration, runTrajectory executes it.
# Expected: (conv KOMO), then (conv runTrajectory); exit 0.
name: experiment_normal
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
  - '(KOMO){ specs="../komo/reach_objA.yaml" }'
rules:
  - { name: run_after_plan, if: ["(conv KOMO)"], then: ["(KOMO)!", "(runTrajectory)"] }
goal: "(conv runTrajectory)"
fail: ["(fileerr KOMO)", "(error KOMO)", "(fileerr runTrajectory)", "(moveerr runTrajectory)",
       "(error runTrajectory)"]
