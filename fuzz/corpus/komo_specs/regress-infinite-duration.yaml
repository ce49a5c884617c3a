T: 10
duration: .inf
objectives:
  - { type: rest }
