# A blocks world: the arm, a table and twelve free 5 cm blocks stacked in three towers of four
# (b0 at the bottom of the first tower, b3 on its top; b4-b7 the second, b8-b11 the third), the
# scene a block-stacking planner starts from. The blocks rest on the table and on each other
# through the world's contact (docs/world.md, "Free objects"); world.blocks checks that they stay
# stacked, bench/world measures the speed.
name: blocks_world
world:
  robot:
    urdf: ../robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0], fixed: true }
    - { name: b0, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, -0.15, 0.0505], mass: 0.1 }
    - { name: b1, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, -0.15, 0.1010], mass: 0.1 }
    - { name: b2, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, -0.15, 0.1515], mass: 0.1 }
    - { name: b3, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, -0.15, 0.2020], mass: 0.1 }
    - { name: b4, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.00, 0.0505], mass: 0.1 }
    - { name: b5, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.00, 0.1010], mass: 0.1 }
    - { name: b6, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.00, 0.1515], mass: 0.1 }
    - { name: b7, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.00, 0.2020], mass: 0.1 }
    - { name: b8, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.15, 0.0505], mass: 0.1 }
    - { name: b9, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.15, 0.1010], mass: 0.1 }
    - { name: b10, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.15, 0.1515], mass: 0.1 }
    - { name: b11, shape: box, size: [0.05, 0.05, 0.05], pos: [0.55, 0.15, 0.2020], mass: 0.1 }
kernel: { rate_hz: 100, clock: lockstep, timeout: 3 }
