# The scene of docs/shell.md's example session and of tests/shell: the 7-DOF arm alone, so that
# (Control qItself) can move it anywhere within its limits. The goal does not end a shell; the
# shell says when it first holds.
name: shell_arm
world:
  robot:
    urdf: ../../../configs/robots/arm7.urdf
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }
kernel: { rate_hz: 100, clock: realtime }
goal: "(conv Control qItself)"
