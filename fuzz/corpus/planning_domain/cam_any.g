# CAM termination scheme T_any (thesis §2.5): when one running action ends, all others end too.
# a1 takes 1 s, a2 3 s, a3 2 s; a3 may start only when nothing runs.
action running ended cut a1 a2 a3

FOL_World{ hasWait=true gamma=1 stepCost=0 timeCost=1 deadEndCost=10 maxHorizon=20 }

START_STATE { (action a1) (action a2) (action a3) }

DecisionRule start_a1 { { (running a1)! (ended a1)! } { (a1)=1 (running a1) } }
DecisionRule start_a2 { { (running a2)! (ended a2)! } { (a2)=3 (running a2) } }
DecisionRule start_a3 { A, { (running A)! (ended a3)! (ended a1) } { (a3)=2 (running a3) } }

# T_any: the first termination cuts every other running action (its go-fact goes).
Rule { A, B, { (Terminate A) (running B) } { (B)! (running B)! (cut B) } }
Rule { A, { (Terminate A) } { (Terminate A)! (running A)! (ended A) } }
Rule { { (ended a3) } { (QUIT) } }
