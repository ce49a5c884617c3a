name: planner_bad_param
kernel: { rate_hz: 100, clock: lockstep, timeout: 2 }
facts:
  - '(Planner){ domain="../../../configs/planning/trap.g" budget=5 }'
  - '(Planner second){ domain="../../../configs/planning/trap.g" rollouts="many" }'
  - '(Planner third){ domain="missing.g" }'
goal: "(conv Planner)"
fail: ["(error Planner)"]
