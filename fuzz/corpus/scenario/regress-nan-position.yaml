name: nan
world:
  objects:
    - { name: ball, shape: sphere, radius: 0.05, pos: [.nan, 0, 0.5] }
