name: truncated
world:
  robot: { urdf: ../../../configs/robots/planar2.urdf,
    q0: [0.1, 