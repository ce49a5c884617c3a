name: forever_realtime
kernel: { rate_hz: 100, clock: realtime, timeout: 60 }
facts: ["(Forever)", "(Counter c)"]
goal: "(never)"
