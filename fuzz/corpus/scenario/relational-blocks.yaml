# A purely relational scenario: the blocks world of blocks.g (original rule format) stacks
# b on a on c by forward chaining alone. No robot, no activity.
name: blocks
kernel: { rate_hz: 100, clock: lockstep, timeout: 5 }
rules_files: [../relational/blocks.g]
facts:
  - "(block a)"
  - "(block b)"
  - "(block c)"
  - "(on a b)"
  - "(on b table)"
  - "(on c table)"
  - "(inhandNil)"
  - "(goal a c)"
  - "(goal b a)"
goal: "(done b a)"
