# A kernel without a world that follows configs/sharing/perception.yaml: it notices when the
# perception kernel's facts go (the kernel was killed: its lease ran out) and when a new
# perception kernel reports them again.
name: listener
kernel: { rate_hz: 100, clock: realtime, timeout: 60 }
share: { domain: 7, name: listener, subscribe: ["(pose _)", "(on _ _)"], lease: 2 }
rules:
  - { name: seen,  if: ["(on objA table)", "(lost objA)!"],           then: ["(seen objA)"] }
  - { name: lost,  if: ["(seen objA)", "(on objA table)!"],           then: ["(seen objA)!", "(lost objA)"] }
  - { name: again, if: ["(lost objA)", "(on objA table)", "(pose objA)"], then: ["(seen again objA)"] }
goal: "(seen again objA)"
