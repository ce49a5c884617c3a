"""What the three strategies share: the reference experiment's requests and outcomes, and the
command line each script has (docs/scripting.md, "The strategies of the thesis")."""
import argparse
import sys
from dataclasses import dataclass

import relact

# KOMO's request when a scenario names none; relative to configs/experiment/, like the
# scenarios' own.
DEFAULT_PLAN = '(KOMO){ specs="../komo/reach_objA.yaml" }'
EXECUTE = "(runTrajectory)"

SUCCESS = "success"
SPECS_BROKEN = "specs broken"
KOMO_ERROR = "KOMO error"
INTERRUPTED = "interrupted"
GAVE_UP = "gave up"

# What the thesis's functions return (§5.2), for the outcomes it names.
THESIS_TEXT = {
    SUCCESS: "Trajektorie wurde erfolgreich ausgefuehrt!",
    SPECS_BROKEN: "Die Datei specs.g ist fehlerhaft!",
    KOMO_ERROR: "KOMO ist fehlerhaft!",
    INTERRUPTED: "Der Vorgang wurde mit Ctrl+C unterbrochen.",  # §5.2: "jederzeit unterbrechbar"
}


@dataclass
class Outcome:
    name: str          # one of SUCCESS, SPECS_BROKEN, KOMO_ERROR, INTERRUPTED, GAVE_UP
    fact: str = ""     # the state fact that decided it, with the kernel's msg
    replans: int = 0   # how often KOMO planned again after a failed execution

    def __str__(self):
        text = THESIS_TEXT.get(self.name, self.name)
        detail = f" {self.fact}" if self.fact else ""
        again = f" after {self.replans} replan(s)" if self.replans else ""
        return f"{self.name}{again}: {text}{detail}"


@dataclass
class Requests:
    plan: str                   # the KOMO fact
    first_execute: str = None   # a runTrajectory fact the scenario starts before any plan


def report(session, state):
    """Prints a state the strategy saw, at its kernel time."""
    print(f"{session.time():8.3f}  {state}", flush=True)


def requests(session):
    """The facts the scenario's own strategy starts with: its KOMO request (else DEFAULT_PLAN)
    and, as in missing_trajectory.yaml, a runTrajectory started before anything was planned."""
    facts = session.scenarioFacts()
    plan = next((f for f in facts if relact.activityKey(f) == "(KOMO)"), DEFAULT_PLAN)
    first = next((f for f in facts if relact.activityKey(f) == EXECUTE), None)
    return Requests(plan, first)


def main(strategy, rules, description):
    """The command line: SCENARIO [--clock] [--out] [--plan] [--quiet]; exit 0 on success,
    1 on any other outcome or a timeout, 2 on bad input."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("scenario", help="e.g. configs/experiment/normal.yaml")
    parser.add_argument("--clock", choices=["lockstep", "realtime"])
    parser.add_argument("--out", default=".", help="where KOMO writes trajectory.dat")
    parser.add_argument("--plan", help="the KOMO fact (default: the scenario's)")
    parser.add_argument("--quiet", action="store_true", help="no kernel log on stderr")
    args = parser.parse_args()
    try:
        with relact.open(args.scenario, args.clock, rules=rules, facts=False, out=args.out,
                         quiet=args.quiet) as s:
            wanted = requests(s)
            if args.plan:
                wanted.plan = args.plan
            try:
                outcome = strategy(s, wanted)
            except relact.Timeout as e:
                print(f"no outcome: {e}")
                print("state:", *s.state(), sep="\n  ")
                return 1
            print(outcome, flush=True)
            return 0 if outcome.name == SUCCESS else 1
    except relact.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
