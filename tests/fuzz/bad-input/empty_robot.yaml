name: empty_robot
world:
  robot: {}
