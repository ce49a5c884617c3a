name: cyclic_urdf
world:
  robot: { urdf: cyclic.urdf }
