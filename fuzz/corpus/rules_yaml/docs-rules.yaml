rules:
  - name: replan_after_move_error   # optional; default rules[<index>]
    vars: [A]                       # the symbols that are variables
    if:   ["(moveerr A)", "(replannable A)", "(busy A)!"]
    then: ["(A)!", '(KOMO){ specs="komo/reach.yaml" }']
    max_fires: 3                    # optional
