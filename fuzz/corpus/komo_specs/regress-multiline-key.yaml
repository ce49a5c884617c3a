T: 10
duration: 1
objectives:
  - { type: rest }
"constrai\nts": 1
