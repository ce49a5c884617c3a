# Deliberately invalid (SPEC §9 "specs file broken"): T must be a number. KOMO reports
# (fileerr KOMO) with a message naming this file, the key and the line.
T: hundred
duration: 4.0
k: 2
output: trajectory.dat
objectives:
  - { type: reach, frame: endeff, target: objA, time: [1.0, 1.0], weight: 100 }
