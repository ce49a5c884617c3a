#!/usr/bin/env python3
"""Algorithm 5.3 of the thesis: the strategy without error handling. It waits for KOMO to
converge and for the trajectory to finish and cannot react to anything else: on a failure it
waits until the scenario's timeout (relact.Timeout), while the failed activity's error fact sits
in the state; the kernel and the other activities go on (thesis §5.3).

    python3 examples/strategies/algorithm_5_3.py configs/experiment/normal.yaml
"""
import experiment as ex


def runKOMOTrajectoryOld(s, wanted):
    if wanted.first_execute is None:
        s.fact(wanted.plan)
        s.waitFor("(conv KOMO)")
        s.fact("(KOMO)!")
        s.fact(ex.EXECUTE)
    else:
        s.fact(wanted.first_execute)
    held = s.waitFor("(conv runTrajectory)")
    s.fact(f"{ex.EXECUTE}!")
    return ex.Outcome(ex.SUCCESS, held)


# The script is the whole strategy: the scenario's rules stay out.
RULES = False
run = runKOMOTrajectoryOld

if __name__ == "__main__":
    raise SystemExit(ex.main(run, rules=RULES, description=__doc__.splitlines()[0]))
