# A stochastic domain where the greedy choice is wrong: the fast fit (1 s) pays more on the
# next step in expectation (0.8 success), but a failure breaks the part and the repair takes
# 20 s; the slow fit (3.5 s) always works. Optimal: slowFit, value 6.3 (tests/planning).
part done broken busy fast slow repair
p1

FOL_World{ hasWait=true gamma=0.9 stepCost=0.1 timeCost=1 deadEndCost=100 maxHorizon=20 }

START_STATE { (part p1) }

DecisionRule fastFit    { X, { (part X) (busy)! (done X)! (broken X)! } { (fast X)=1 (busy) } }
DecisionRule slowFit    { X, { (part X) (busy)! (done X)! (broken X)! } { (slow X)=3.5 (busy) } }
DecisionRule repairPart { X, { (broken X) (busy)! } { (repair X)=20 (busy) } }

Rule { X, { (Terminate fast X) } { (Terminate fast X)! (busy)! (done X) }
                                 { (Terminate fast X)! (busy)! (broken X) } p=[.8 .2] }
Rule { X, { (Terminate slow X) } { (Terminate slow X)! (busy)! (done X) } }
Rule { X, { (Terminate repair X) } { (Terminate repair X)! (busy)! (broken X)! } }
Rule { X, { (done X) } { (QUIT) } }

REWARD { tree { leaf { X, { (done X) } r=10 } } }
