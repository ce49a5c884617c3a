name: unknown_key
world:
  objects:
    - { name: box1, shape: box, size: [0.1, 0.1, 0.1], colour: red }
