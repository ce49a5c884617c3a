# Two ways to grasp one object, worked by hand in tests/planning/RapSimulatorTest.cpp:
# a quick grasp (1.5 s) that slips with p=0.2, and a slow one (4 s) that always holds.
hand obj busy grasped quick slow
handL objA

FOL_World{ hasWait=true gamma=0.9 stepCost=0.1 timeCost=1 deadEndCost=100 maxHorizon=20 }

START_STATE { (hand handL) (obj objA) }

DecisionRule quickGrasp { H, O, { (hand H) (obj O) (busy H)! (grasped O)! }
                                { (quick H O)=1.5 (busy H) } }
DecisionRule slowGrasp  { H, O, { (hand H) (obj O) (busy H)! (grasped O)! }
                                { (slow H O)=4 (busy H) } }

# The termination rules: the quick grasp holds with p=0.8 (first block) or slips.
Rule { H, O, { (Terminate quick H O) }
             { (Terminate quick H O)! (busy H)! (grasped O) }
             { (Terminate quick H O)! (busy H)! }
             p=[0.8 0.2] }
Rule { H, O, { (Terminate slow H O) } { (Terminate slow H O)! (busy H)! (grasped O) } }
Rule { O, { (grasped O) } { (QUIT) } }

REWARD { tree { leaf { O, { (grasped O) }, r=10 } weight=1 } }
