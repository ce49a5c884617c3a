# A first scenario: two timers in sequence, chained by a rule. No robot needed.
name: timers
kernel: { rate_hz: 100, clock: lockstep, timeout: 10 }
facts:
  - '(Timer first){ duration=0.5 }'
rules:
  - name: second_after_first
    if:   ["(conv Timer first)"]
    then: ["(Timer first)!", "(Timer second){ duration=1.0 }"]
goal: "(conv Timer second)"
fail: ["(error Timer first)", "(error Timer second)"]
