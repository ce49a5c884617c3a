# blocks world
Rule { X, Y, { (on X Y) (clear X) } { (on X Y)! (inhand X) } }
Rule putdown { X, Y, { (inhand X) (goal X Y) (clear Y) }
                     { (inhand X)! (on X Y){ placed=true } (inhandNil) } }
(on a b)
