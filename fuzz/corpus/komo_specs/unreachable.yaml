# A target 3 m from the base, far outside the 7-DOF arm's reach (about 1.3 m): KOMO must
# report (error KOMO) instead of writing a trajectory.
T: 100
duration: 4.0
k: 2
output: trajectory.dat
objectives:
  - { type: reach, frame: endeff, target: [3.0, 0.0, 0.5], time: [1.0, 1.0], weight: 100, tolerance: 0.01 }
  - { type: rest, time: [1.0, 1.0], weight: 10 }
constraints:
  - { type: collision, margin: 0.03, objects: [table, obstacle] }
  - { type: joint_limits }
