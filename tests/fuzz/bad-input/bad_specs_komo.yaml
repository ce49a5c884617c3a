T: many
duration: 2.0
objectives:
  - { type: rest }
