# The task of configs/planning/robot.yaml: touch one of two targets, then return home. Each reach
# is a durative action that the scenario maps to a Control activity on the arm. The near target
# (objA) is the planner's first choice; its reach ends with the first block on (conv ...) and
# with the last block on (moveerr ...) and the other failures. Once objA's reach has failed on
# the robot, its outcome counts make objB the better choice.
target picked at busy reach
objA objB home

FOL_World{ hasWait=true gamma=0.95 stepCost=0.1 timeCost=1 deadEndCost=100 maxHorizon=12 }

START_STATE { (target objA) (target objB) }

DecisionRule reachA     { { (busy)! (picked)! } { (reach objA)=2 (busy) } }
DecisionRule reachB     { { (busy)! (picked)! } { (reach objB)=2.5 (busy) } }
DecisionRule returnHome { { (picked) (busy)! (at home)! } { (reach home)=2 (busy) } }

Rule reachedA { { (Terminate reach objA) }
                { (Terminate reach objA)! (busy)! (picked) }
                { (Terminate reach objA)! (busy)! }
                p=[0.9 0.1] }
Rule reachedB { { (Terminate reach objB) }
                { (Terminate reach objB)! (busy)! (picked) }
                { (Terminate reach objB)! (busy)! }
                p=[0.9 0.1] }
Rule reachedHome { { (Terminate reach home) } { (Terminate reach home)! (busy)! (at home) } }
Rule { { (picked) (at home) } { (QUIT) } }

REWARD { tree { leaf { { (QUIT) } r=10 } } }
