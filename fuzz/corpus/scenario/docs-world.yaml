name: docs_world
world:
  gravity: -9.81                  # m/s^2 along world z (default -9.81)
  robot:                          # optional
    urdf: ../robots/arm7.urdf        # required; relative to the scenario file
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]  # default: zeros, clamped into the limits
    base: { pos: [0, 0, 0], rpy: [0, 0, 0] }   # pose of the URDF root link in the world
    frames:                       # named frames for planners and controllers
      endeff: { link: link7, pos: [0, 0, 0.1], rpy: [0, 0, 0] }
    driver: { enabled: true, kp: 2500, kd: 100, gravity_compensation: true }
  objects:
    - { name: table, shape: box,      size: [1.2, 0.8, 0.05], pos: [0.5, 0, 0], fixed: true }
    - { name: objA,  shape: sphere,   radius: 0.03, pos: [0.55, 0.25, 0.055] }
    - { name: can,   shape: cylinder, radius: 0.03, length: 0.12, pos: [0.7, -0.1, 0.085], mass: 0.3 }
  simulation: { integrator: semi_explicit_euler, step: 0.001, accuracy: 1e-4 }
  contact:    { friction: 0.5, stiffness_scale: 1.0 }
