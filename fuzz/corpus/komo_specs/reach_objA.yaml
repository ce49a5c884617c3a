# KOMO specs of the reference experiment (SPEC §9): the 7-DOF arm's end effector goes from the
# robot's current configuration to 5 cm above objA, around the obstacle, and comes to rest.
T: 100                  # time steps
duration: 4.0           # seconds
k: 2                    # Markov order: squared accelerations
output: trajectory.dat  # in the run's output folder
objectives:
  - { type: reach, frame: endeff, target: objA, offset: [0, 0, 0.05], time: [1.0, 1.0], weight: 100, tolerance: 0.01 }
  - { type: rest, time: [1.0, 1.0], weight: 10 }
constraints:
  # objA is what we reach for: the arm keeps its margin to the table and the obstacle only.
  - { type: collision, margin: 0.03, objects: [table, obstacle] }
  - { type: joint_limits, margin: 0.02 }
