name: isolated_timers
kernel: { rate_hz: 100, step_timeout: 1, worker_memory_mb: 512 }
plugins: { isolate: [Timer] }
facts: ['(Timer short){ duration=0.2 }']
rules:
  - { name: then_long, if: ["(conv Timer short)"], then: ['(Timer long){ duration=0.3 }'] }
goal: "(conv Timer long)"
