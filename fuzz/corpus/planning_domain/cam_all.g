# CAM termination scheme T_all (thesis §2.5): the actions started together all run to their end
# before a new one starts. A `blocked` fact, set at the first termination while others still
# run, keeps every start rule from applying until nothing runs. a1 1 s, a2 3 s, a3 2 s.
action running ended blocked a1 a2 a3

FOL_World{ hasWait=true gamma=1 stepCost=0 timeCost=1 deadEndCost=10 maxHorizon=20 }

START_STATE { (action a1) (action a2) (action a3) }

DecisionRule start_a1 { { (blocked)! (running a1)! (ended a1)! } { (a1)=1 (running a1) } }
DecisionRule start_a2 { { (blocked)! (running a2)! (ended a2)! } { (a2)=3 (running a2) } }
DecisionRule start_a3 { { (blocked)! (running a3)! (ended a3)! (ended a1) }
                        { (a3)=2 (running a3) } }

Rule { A, { (Terminate A) } { (Terminate A)! (running A)! (ended A) (blocked) } }
# Unblocked once nothing runs (A is existential: "no running fact at all").
Rule { A, { (blocked) (running A)! } { (blocked)! } }
Rule { { (ended a2) (ended a3) } { (QUIT) } }
