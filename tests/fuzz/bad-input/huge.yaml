name: huge
world:
  objects:
    - { name: slab, shape: box, size: [1e300, 1, 1], pos: [0, 0, 0] }
