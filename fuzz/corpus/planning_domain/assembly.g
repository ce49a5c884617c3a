# Two-handed assembly in the blocks style of the original FOL_World domains: one hand holds the
# base steady while the other fixes objA and objB onto it. Grasping takes 2 s and fails with
# p=0.1 (the part stays on the table); fixing takes 3 s; releasing 1 s. A hand that picked up
# the wrong part has to release it first. The benchmark in bench/planning runs on this domain.

# predicates
hand part attachable free onTable busy holding fixed jammed grasping fixing pressing reworking releasing
# constants
handL handR base objA objB

FOL_World{ hasWait=true gamma=0.95 stepCost=0.1 timeCost=1 deadEndCost=100 maxHorizon=30 }

START_STATE {
  (hand handL) (hand handR) (free handL) (free handR)
  (part base) (part objA) (part objB) (attachable objA) (attachable objB)
  (onTable base) (onTable objA) (onTable objB)
}

DecisionRule grasp   { H, O, { (hand H) (part O) (free H) (onTable O) (busy H)! }
                             { (grasping H O)=2 (busy H) (free H)! (onTable O)! } }
DecisionRule fix     { H, O, S, { (holding H O) (attachable O) (jammed O)! (holding S base) (busy H)! (busy S)! }
                                { (fixing H O S)=3 (busy H) (busy S) } }
# Press-fitting is quicker (1 s) but jams the part with p=0.3; a jammed part needs 12 s rework.
DecisionRule press   { H, O, S, { (holding H O) (attachable O) (jammed O)! (holding S base) (busy H)! (busy S)! }
                                { (pressing H O S)=1 (busy H) (busy S) } }
DecisionRule rework  { H, O, S, { (jammed O) (holding H O) (holding S base) (busy H)! (busy S)! }
                                { (reworking H O S)=12 (busy H) (busy S) } }
DecisionRule release { H, O, { (holding H O) (busy H)! }
                             { (releasing H O)=1 (busy H) } }

# A grasp holds with p=0.9; otherwise the part is still on the table.
Rule graspEnds { H, O, { (Terminate grasping H O) }
             { (Terminate grasping H O)! (busy H)! (holding H O) }
             { (Terminate grasping H O)! (busy H)! (free H) (onTable O) }
             p=[0.9 0.1] }
Rule fixEnds { H, O, S, { (Terminate fixing H O S) }
                { (Terminate fixing H O S)! (busy H)! (busy S)! (holding H O)! (free H) (fixed O) } }
Rule pressEnds { H, O, S, { (Terminate pressing H O S) }
                { (Terminate pressing H O S)! (busy H)! (busy S)! (holding H O)! (free H) (fixed O) }
                { (Terminate pressing H O S)! (busy H)! (busy S)! (jammed O) }
                p=[0.7 0.3] }
Rule reworkEnds { H, O, S, { (Terminate reworking H O S) }
                { (Terminate reworking H O S)! (busy H)! (busy S)! (jammed O)! (holding H O)! (free H) (fixed O) } }
Rule releaseEnds { H, O, { (Terminate releasing H O) }
             { (Terminate releasing H O)! (busy H)! (holding H O)! (free H) (onTable O) } }
Rule assembled { { (fixed objA) (fixed objB) } { (QUIT) } }

REWARD {
  tree {
    leaf { { (fixed objA) (fixed objB) } r=100 }
    weight=1
  }
}
