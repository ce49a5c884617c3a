# A purely relational scene for the piped shell test: a rule reacts to a converged timer.
name: shell_timers
kernel: { rate_hz: 100 }
facts: ["(ready)"]
rules:
  - { name: note_done, vars: [X], if: ["(conv Timer X)"], then: ["(done X)"] }
