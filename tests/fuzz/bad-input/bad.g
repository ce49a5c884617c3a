# a rule whose effect uses a variable no condition binds
Rule { X, Y, { (on X table) } { (clear Y) } }
