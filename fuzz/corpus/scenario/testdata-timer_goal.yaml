name: timer_goal
kernel: { rate_hz: 100, clock: lockstep, timeout: 5 }
facts: ['(Timer){ duration=0.5 }']
rules:
  - { name: then_second, if: ["(conv Timer)"], then: ["(Timer)!", "(Timer second){ duration=0.25 }"] }
goal: "(conv Timer second)"
