# KOMO specs for the interrupt variant (interrupt.yaml): reach_objA.yaml's problem at a fine
# time resolution (T = 3000), so that the solve lasts long enough (about a second) for a
# Ctrl+C to arrive while KOMO is still iterating.
T: 3000
duration: 4.0
k: 2
output: trajectory.dat
objectives:
  - { type: reach, frame: endeff, target: objA, offset: [0, 0, 0.05], time: [1.0, 1.0], weight: 100, tolerance: 0.01 }
  - { type: rest, time: [1.0, 1.0], weight: 10 }
constraints:
  - { type: collision, margin: 0.03, objects: [table, obstacle] }
  - { type: joint_limits, margin: 0.02 }
