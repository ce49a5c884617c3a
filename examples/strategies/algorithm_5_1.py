#!/usr/bin/env python3
"""Algorithm 5.1 of the thesis: plan with KOMO, execute with runTrajectory, react to every
failure. The script is the whole strategy: the scenario's rules and facts are left out.

    python3 examples/strategies/algorithm_5_1.py configs/experiment/obstacle.yaml --out /tmp/x

Where the thesis's listing has slips (unbalanced parentheses, an `isTrue` branch that cannot be
reached, an endless loop after KOMO ran), this follows its state graph (Figure 5.2). After a
move error the arm first settles for a second at runTrajectory's back-off point, since a plan
from inside the obstacle's margin is infeasible (docs/experiment.md).
"""
import experiment as ex


def finish(s, activity):
    """Removes an activity's fact (its state fact goes with it)."""
    s.fact(f"{activity}!")


def plan(s, request):
    """Runs KOMO to its end; returns its final state fact."""
    s.fact(request)
    state = s.waitForActivity("(KOMO)")
    ex.report(s, state)
    if state and state.startswith("(running KOMO)"):
        state = s.waitForActivity("(KOMO)")
        ex.report(s, state)
    finish(s, "(KOMO)")
    return state or ""


def execute(s, request):
    """Runs runTrajectory to its end; returns its final state fact."""
    s.fact(request)
    state = s.waitForActivity(ex.EXECUTE)
    ex.report(s, state)
    if state and state.startswith("(running runTrajectory)"):
        state = s.waitForActivity(ex.EXECUTE)
        ex.report(s, state)
    return state or ""


def runKOMOTrajectory(s, wanted, max_replans=3, settle=1.0):
    replans = 0
    pending = wanted.first_execute  # missing_trajectory.yaml executes before it plans
    while True:
        if pending is None:
            state = plan(s, wanted.plan)
            if state.startswith("(fileerr KOMO)"):
                return ex.Outcome(ex.SPECS_BROKEN, state, replans)
            if state.startswith("(abort KOMO)"):
                return ex.Outcome(ex.INTERRUPTED, state, replans)
            if not state.startswith("(conv KOMO)"):
                return ex.Outcome(ex.KOMO_ERROR, state, replans)
            pending = ex.EXECUTE
        state = execute(s, pending)
        pending = None
        finish(s, ex.EXECUTE)
        if state.startswith("(conv runTrajectory)"):
            return ex.Outcome(ex.SUCCESS, state, replans)
        if state.startswith("(abort runTrajectory)"):
            return ex.Outcome(ex.INTERRUPTED, state, replans)
        if replans == max_replans:
            return ex.Outcome(ex.GAVE_UP, state, replans)
        if state.startswith("(moveerr runTrajectory)"):
            s.sleep(settle)  # the arm backs off and comes to rest before KOMO plans from there
        print("KOMO wird erneut ausgefuehrt", flush=True)
        replans += 1


# The script is the whole strategy: the scenario's rules stay out.
RULES = False
run = runKOMOTrajectory

if __name__ == "__main__":
    raise SystemExit(ex.main(run, rules=RULES, description=__doc__.splitlines()[0]))
