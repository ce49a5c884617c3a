name: timer_timeout
kernel: { rate_hz: 100, timeout: 0.5 }
facts: ['(Timer){ duration=10 }']
goal: "(conv Timer)"
