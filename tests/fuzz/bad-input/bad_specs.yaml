name: bad_specs
world:
  robot: { urdf: ../../../configs/robots/planar2.urdf }
facts: ['(KOMO){ specs="bad_specs_komo.yaml" }']
