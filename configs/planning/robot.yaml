# The Planner closes the loop on the simulated 7-DOF arm (docs/planning.md). It plans over
# robot_tasks.g; each (reach X) go-fact starts (Control pos endeff X). 0.3 s into the reach of
# objA an obstacle is moved onto the target, Control reports moveerr, the planner's outcome
# counts for reachedA change, and it reaches objB instead, then returns home.
# Expected: (moveerr Control pos endeff objA), (decision reachB), (conv Planner); exit 0.
name: planning_robot
world:
  robot:
    urdf: ../robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    - { name: objA,     shape: sphere, radius: 0.02, pos: [0.5, 0.3, 0.15],   fixed: true }
    - { name: objB,     shape: sphere, radius: 0.02, pos: [0.5, -0.3, 0.15],  fixed: true }
    - { name: home,     shape: sphere, radius: 0.02, pos: [0.35, 0, 0.45],    fixed: true }
    - { name: obstacle, shape: box, size: [0.16, 0.16, 0.16], pos: [-0.8, 0.8, 0.1], fixed: true }
kernel: { rate_hz: 100, clock: lockstep, timeout: 40 }
planning:
  actions:
    reach: '(Control pos endeff $1){ tol=.03 offset=[0, 0, 0.1] }'
facts:
  # rollouts, not budget_ms: a wall-clock budget would make lockstep runs differ.
  - '(Planner){ domain="robot_tasks.g" solver=mcts rollouts=400 }'
events:
  - { when: "(running Control pos endeff objA)", after: 0.3, move: obstacle, to: [0.5, 0.3, 0.25] }
goal: "(conv Planner)"
fail: ["(error Planner)", "(fileerr Planner)"]
