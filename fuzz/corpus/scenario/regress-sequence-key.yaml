name: x
world:
  objects: []
  [1, 2]: 3
