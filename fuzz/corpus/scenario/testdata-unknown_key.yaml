name: unknown_key
kernel: { rate_hz: 100 }
colour: blue
