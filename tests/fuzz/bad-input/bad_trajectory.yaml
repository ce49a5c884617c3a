name: bad_trajectory
world:
  robot: { urdf: ../../../configs/robots/planar2.urdf }
facts: ['(runTrajectory){ file="bad_trajectory.dat" }']
