# Both simulated sensors (docs/sensors.md): the detector sees objA resting on the table, a rule
# swings the arm into the wall, the contact sensor reports the touch, a rule stops the arm.
# The table is the reference experiment's (configs/experiment), clear of the arm's base.
name: sensors
world:
  robot:
    urdf: ../robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
  objects:
    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0], fixed: true }
    - { name: objA,  shape: box, size: [0.06, 0.06, 0.06], pos: [0.6, 0.25, 0.055] }
    - { name: wall,  shape: box, size: [0.1, 0.1, 0.1], pos: [0.198, 0.108, 0.554], fixed: true }
kernel: { rate_hz: 100, clock: lockstep, timeout: 10 }
facts:
  - '(ObjectDetector){ rate=10 noise=0.002 seed=1 }'
  - '(ContactSensor){ links="link6 link7" objects="wall" }'
rules:
  - name: swing_once_objA_is_on_the_table
    if:   ["(on objA table)", "(touched wall)!"]
    then: ['(Control qItself){ target=[1.0, -0.4, 0, -2.0, 0, 1.6, 0.8] }']
  - name: stop_at_the_wall
    if:   ["(contact link7 wall)"]
    then: ["(Control qItself)!", "(touched wall)"]
goal: "(touched wall)"
fail: ["(error ObjectDetector)", "(error ContactSensor)", "(moveerr Control qItself)"]
