name: timer_fail
kernel: { rate_hz: 100, timeout: 5 }
facts: ['(Timer){ duration=-1 }']
goal: "(conv Timer)"
fail: ["(error Timer)"]
