#!/usr/bin/env python3
"""Algorithm 5.2 of the thesis: the strategy when the activities handle their own transitions
(KOMO starts runTrajectory when it converges, a failed execution plans again). Here those
transitions are the scenario's rules (run_after_plan, plan_when_no_file, back_off, replan), so
the script only starts the first activity and waits for an outcome.

    python3 examples/strategies/algorithm_5_2.py configs/experiment/missing_trajectory.yaml

The thesis's loop polls isTrue() and keeps looping after "KOMO ist fehlerhaft!"; in lockstep
time stands still while a script polls, so this waits for the facts instead and returns.
"""
import experiment as ex


def runKOMOTrajectoryNew(s, wanted):
    s.fact(wanted.first_execute or wanted.plan)
    held = s.waitFor("(fileerr KOMO)", "(error KOMO)", "(abort KOMO)", "(conv runTrajectory)")
    if held.startswith("(fileerr KOMO)"):
        return ex.Outcome(ex.SPECS_BROKEN, held)
    if held.startswith("(error KOMO)"):
        return ex.Outcome(ex.KOMO_ERROR, held)
    if held.startswith("(abort KOMO)"):
        return ex.Outcome(ex.INTERRUPTED, held)
    s.fact(f"{ex.EXECUTE}!")
    return ex.Outcome(ex.SUCCESS, held, failed_executions(s))


def failed_executions(s):
    """How often the rules planned again: the file and move errors of runTrajectory so far."""
    failed = ("(fileerr runTrajectory)", "(moveerr runTrajectory)")
    return sum(1 for _, op, f in s.events() if op == "add" and f.startswith(failed))


# The scenario's rules are the activities' own transitions.
RULES = True
run = runKOMOTrajectoryNew

if __name__ == "__main__":
    raise SystemExit(ex.main(run, rules=RULES, description=__doc__.splitlines()[0]))
