T: 1e20
duration: 1
objectives:
  - { type: rest }
