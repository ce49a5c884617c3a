name: empty_urdf
world:
  robot: { urdf: empty.urdf }
