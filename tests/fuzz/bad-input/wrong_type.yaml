name: wrong_type
kernel: { rate_hz: fast }
