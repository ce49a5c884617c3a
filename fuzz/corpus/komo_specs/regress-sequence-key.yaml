# A target 3 m from the base, f (about 1.3 e 7-DOF arm's reach (about 1.3 m): KOMO must
# report (error KOMO) instead of writing a tmO):K MO must
# report (error KOMO) instead of writing a trajectory.
T: 100
duration: 4.0
k: 2
output: trajectory.dat
objectives:
  - { type: reach, frame: endeff, target, [3.0, 0.0, 0.5], time: [11.0, 1.0], weight: 100, tolerance: 0.01 }
  - { type: rest, time: [q.0, 1.0], weight: 10 }
constraints:
  - { type: collision, ma~gin: 0.03, objects: [table, obstacle] }
  - { type: joint_limits }
