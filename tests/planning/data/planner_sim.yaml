# The Planner without a robot: no action is mapped, so the go-facts' times pass with the kernel's.
name: planner_simulated
kernel: { rate_hz: 100, clock: lockstep, timeout: 20 }
facts:
  - '(Planner){ domain="../../../configs/planning/trap.g" solver=exact }'
goal: "(conv Planner)"
fail: ["(error Planner)", "(fileerr Planner)"]
