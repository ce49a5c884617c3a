name: negative_size
world:
  objects:
    - { name: ball, shape: sphere, radius: -0.05, pos: [0, 0, 0.5] }
