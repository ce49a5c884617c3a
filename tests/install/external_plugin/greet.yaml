name: greet
kernel: { rate_hz: 100, timeout: 5 }
facts: ['(Greeter){ who="relact" }', '(Timer){ duration=0.1 }']
rules:
  - { name: both, if: ["(conv Greeter)", "(conv Timer)"], then: ["(done)"] }
goal: "(done)"
