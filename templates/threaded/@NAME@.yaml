# A scenario that runs @NAME@:  relact run @NAME@.yaml --plugin-path build
name: @NAME@_example
kernel: { rate_hz: 100, clock: lockstep, timeout: 5 }
facts: ['(@NAME@){ terms=1000000 }']
goal: "(conv @NAME@)"
fail: ["(error @NAME@)"]
