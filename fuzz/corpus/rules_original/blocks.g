# Blocks world in the original rule format (SPEC §3):
#   Rule [name] { variables, { conditions } { effects } }
# A trailing '!' on a condition is negation as failure, on an effect a removal. A variable
# that appears only in negated conditions is existential: "(on Y X)!" means nothing is on X.
#
# The SPEC's own example, picking up any clear block, reads the same way:
#   Rule { X, Y, { (on X Y) (clear X) } { (on X Y)! (inhand X) } }
# Here pick-up is guarded by a goal so that the strategy ends in a fixpoint.

# Derived: a block with nothing on it is clear; it stops being clear when something lands on it.
Rule clear   { X, Y, { (block X) (on Y X)! } { (clear X) } }
Rule covered { X, Y, { (on Y X) (clear X) } { (clear X)! } }

# Strategy: a block that should be somewhere else is wanted, picked up with an empty hand,
# and put down on its target once that is clear.
Rule want    { X, Y, { (goal X Y) (on X Y)! (done X Y)! } { (want X) } }
Rule pickup  { X, Y, { (want X) (on X Y) (clear X) (inhandNil) }
                     { (on X Y)! (inhand X) (inhandNil)! } }
Rule putdown { X, Y, { (inhand X) (goal X Y) (clear Y) }
                     { (inhand X)! (on X Y){ placed=true } (inhandNil) (want X)! (done X Y) } }
