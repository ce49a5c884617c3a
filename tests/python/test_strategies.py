"""Algorithms 5.1, 5.2 and 5.3 (examples/strategies) on every variant of the reference
experiment: the outcome the thesis names and the facts in the order they came."""
import importlib
import os
import subprocess
import sys
import threading

import harness
from harness import TempDirTest, added, experiment, in_order

import experiment as ex
import relact

Q0 = [0, -0.4, 0, -2.0, 0, 1.6, 0.8]


def run(algorithm, variant, out):
    """Runs one strategy in-process; returns (outcome or the Timeout, added facts, session
    state at the end, events)."""
    module = importlib.import_module(f"algorithm_5_{algorithm}")
    with relact.open(experiment(variant), rules=module.RULES, facts=False, out=out,
                     quiet=True) as s:
        try:
            outcome = module.run(s, ex.requests(s))
        except relact.Timeout as e:
            outcome = e
        return outcome, added(s), s.state(), s.events()


def first_row(path):
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                return [float(x) for x in line.split()]


class StrategyChecks:
    """The checks every strategy with error handling (5.1, 5.2) must pass."""
    algorithm = None

    def strategy(self, variant):
        return run(self.algorithm, variant, self.out)

    def test_normal_succeeds(self):
        outcome, facts, _, _ = self.strategy("normal")
        self.assertEqual(outcome.name, ex.SUCCESS, outcome)
        self.assertEqual(outcome.replans, 0)
        self.assertTrue(in_order(facts, ["(running KOMO)", "(conv KOMO)", "(runTrajectory)",
                                         "(running runTrajectory)", "(conv runTrajectory)"]), facts)
        self.assertEqual(facts.count("(conv KOMO)"), 1)
        self.assertTrue(os.path.exists(os.path.join(self.out, "trajectory.dat")))

    def test_broken_specs_is_reported(self):
        outcome, facts, _, _ = self.strategy("broken_specs")
        self.assertEqual(outcome.name, ex.SPECS_BROKEN, outcome)
        self.assertIn("broken.yaml:3", outcome.fact)  # the kernel's message, file and line
        self.assertNotIn("(runTrajectory)", facts)

    def test_komo_error_is_reported(self):
        outcome, facts, _, _ = self.strategy("unreachable")
        self.assertEqual(outcome.name, ex.KOMO_ERROR, outcome)
        self.assertTrue(outcome.fact.startswith("(error KOMO)"), outcome.fact)
        self.assertNotIn("(runTrajectory)", facts)
        self.assertFalse(os.path.exists(os.path.join(self.out, "trajectory.dat")))

    def test_missing_trajectory_plans_and_succeeds(self):
        outcome, facts, _, _ = self.strategy("missing_trajectory")
        self.assertEqual(outcome.name, ex.SUCCESS, outcome)
        self.assertEqual(outcome.replans, 1)
        self.assertTrue(in_order(facts, ["(fileerr runTrajectory)", "(running KOMO)",
                                         "(conv KOMO)", "(running runTrajectory)",
                                         "(conv runTrajectory)"]), facts)
        self.assertEqual(facts.count("(fileerr runTrajectory)"), 1)

    def test_obstacle_replans_from_where_the_robot_stands(self):
        outcome, facts, _, events = self.strategy("obstacle")
        self.assertEqual(outcome.name, ex.SUCCESS, outcome)
        self.assertEqual(outcome.replans, 1)
        self.assertTrue(in_order(facts, ["(conv KOMO)", "(running runTrajectory)",
                                         "(moveerr runTrajectory)", "(running KOMO)",
                                         "(conv KOMO)", "(running runTrajectory)",
                                         "(conv runTrajectory)"]), facts)
        self.assertEqual(facts.count("(conv KOMO)"), 2)
        times = [t for t, op, f in events if op == "add" and f.startswith("(running KOMO)")]
        moveerr = next(t for t, op, f in events if f.startswith("(moveerr runTrajectory)"))
        self.assertGreaterEqual(times[1] - moveerr, 1.0 - 1e-9)  # the arm settled first
        row = first_row(os.path.join(self.out, "trajectory.dat"))
        self.assertEqual(row[0], 0.0)
        self.assertGreater(max(abs(a - b) for a, b in zip(row[1:], Q0)), 0.05)


class Algorithm51Test(StrategyChecks, TempDirTest):
    algorithm = 1

    def test_lockstep_runs_are_deterministic(self):
        _, _, _, first = self.strategy("obstacle")
        _, _, _, second = self.strategy("obstacle")
        self.assertEqual(first, second)


class Algorithm52Test(StrategyChecks, TempDirTest):
    algorithm = 2

    def test_the_rules_do_the_replanning(self):
        _, facts, _, _ = self.strategy("obstacle")
        self.assertIn("(conv Timer settle)", facts)  # rule back_off, then rule replan


class Algorithm53Test(TempDirTest):
    """Without error handling: success when nothing fails, otherwise no outcome at all (the
    wait runs into the scenario's timeout) while the error fact sits in the state."""

    def test_normal_succeeds(self):
        outcome, facts, _, _ = run(3, "normal", self.out)
        self.assertEqual(outcome.name, ex.SUCCESS, outcome)
        self.assertTrue(in_order(facts, ["(conv KOMO)", "(conv runTrajectory)"]), facts)

    def test_every_failure_leaves_it_waiting_until_the_timeout(self):
        expected = {"broken_specs": "(fileerr KOMO)", "unreachable": "(error KOMO)",
                    "missing_trajectory": "(fileerr runTrajectory)",
                    "obstacle": "(moveerr runTrajectory)"}
        for variant, error in expected.items():
            with self.subTest(variant=variant):
                outcome, facts, state, _ = run(3, variant, self.out)
                self.assertIsInstance(outcome, relact.Timeout)
                self.assertIn("30.000 s", str(outcome))
                self.assertTrue(any(f.startswith(error) for f in state), state)
                self.assertEqual(facts.count("(running KOMO)"), 0 if "trajectory" in variant
                                 else 1)


class InterruptedStrategyTest(TempDirTest):
    """interrupt.yaml's slow plan, interrupted (as by Ctrl+C) by another thread while KOMO
    plans: 5.1 and 5.2 report it, 5.3 cannot."""

    def interrupted(self, algorithm):
        module = importlib.import_module(f"algorithm_5_{algorithm}")
        with relact.open(experiment("interrupt"), rules=module.RULES, facts=False, out=self.out,
                         quiet=True) as s:
            def interrupt_while_komo_plans():
                while (s.activityState("(KOMO)") or "").startswith("(running KOMO)") is False:
                    threading.Event().wait(0.001)
                s.interrupt()
            t = threading.Thread(target=interrupt_while_komo_plans)
            t.start()
            try:
                outcome = module.run(s, ex.requests(s))
            except relact.Timeout as e:
                outcome = e
            t.join()
            return outcome, added(s), s.state()

    def test_5_1_and_5_2_report_the_interruption(self):
        for algorithm in (1, 2):
            with self.subTest(algorithm=algorithm):
                outcome, facts, _ = self.interrupted(algorithm)
                self.assertEqual(outcome.name, ex.INTERRUPTED, outcome)
                self.assertTrue(outcome.fact.startswith("(abort KOMO)"), outcome.fact)
                self.assertNotIn("(conv KOMO)", facts)

    def test_5_3_waits_until_the_timeout(self):
        outcome, _, state = self.interrupted(3)
        self.assertIsInstance(outcome, relact.Timeout)
        self.assertIn("(abort KOMO)", state)


class CommandLineTest(TempDirTest):
    def script(self, algorithm, variant):
        path = os.path.join(harness.STRATEGIES, f"algorithm_5_{algorithm}.py")
        return subprocess.run([sys.executable, path, experiment(variant), "--out", self.out,
                               "--quiet"], capture_output=True, text=True, timeout=300)

    def test_exit_codes_and_the_printed_outcome(self):
        cases = [(1, "obstacle", 0, "success after 1 replan(s)"),
                 (2, "broken_specs", 1, "Die Datei specs.g ist fehlerhaft!"),
                 (3, "unreachable", 1, "no outcome: waitFor((conv KOMO))")]
        for algorithm, variant, code, text in cases:
            with self.subTest(algorithm=algorithm, variant=variant):
                p = self.script(algorithm, variant)
                self.assertEqual(p.returncode, code, p.stdout + p.stderr)
                self.assertIn(text, p.stdout)

    def test_a_missing_scenario_exits_2_naming_it(self):
        p = self.script(1, "no_such_variant")
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        self.assertIn("no_such_variant.yaml", p.stderr)


if __name__ == "__main__":
    harness.main("python strategies")
