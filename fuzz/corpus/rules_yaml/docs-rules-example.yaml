facts:
  - "(replannable runTrajectory)"
rules:
  - name: plan
    if: ["(KOMO)!", "(runTrajectory)!", "(planned)!"]
    then: ['(KOMO){ specs="komo/reach.yaml" }', "(planned)"]
  - name: run_after_plan
    if: ["(conv KOMO)"]
    then: ["(KOMO)!", '(runTrajectory){ file="trajectory.dat" track_tol=0.1 }']
  - name: replan_after_move_error
    vars: [A]
    if: ["(moveerr A)", "(replannable A)"]
    then: ["(A)!", "(moveerr A)!", '(KOMO){ specs="komo/reach.yaml" }']
    max_fires: 2
