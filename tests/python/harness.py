"""Shared by the Python suites: where things are, a fresh output folder per test, and a runner
whose last line is the summary ("session: 12 tests, 12 passed, 0 failed")."""
import os
import shutil
import sys
import tempfile
import unittest

SOURCE = os.environ.get("RELACT_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIGS = os.path.join(SOURCE, "configs")
EXPERIMENT = os.path.join(CONFIGS, "experiment")
STRATEGIES = os.path.join(SOURCE, "examples", "strategies")
TIMERS = os.path.join(CONFIGS, "examples", "timers.yaml")
VARIANTS = ["normal", "broken_specs", "unreachable", "missing_trajectory", "obstacle"]

if STRATEGIES not in sys.path:
    sys.path.insert(0, STRATEGIES)


def experiment(variant):
    return os.path.join(EXPERIMENT, variant + ".yaml")


class TempDirTest(unittest.TestCase):
    """A test with its own output folder, self.out, removed afterwards."""

    def setUp(self):
        self.out = tempfile.mkdtemp(prefix="relact-python-")

    def tearDown(self):
        shutil.rmtree(self.out, ignore_errors=True)


def added(session):
    """The facts added so far, in order, without parameters: '(conv KOMO)'."""
    return [f[:f.index(")") + 1] for _, op, f in session.events() if op == "add"]


def in_order(facts, expected):
    """True when `expected` appears in `facts` in this order (others may come between)."""
    it = iter(facts)
    return all(any(f == e for f in it) for e in expected)


def main(name):
    suite = unittest.defaultTestLoader.loadTestsFromModule(sys.modules["__main__"])
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=2).run(suite)
    failed = len(result.failures) + len(result.errors)
    print(f"{name}: {result.testsRun} tests, {result.testsRun - failed} passed, {failed} failed")
    sys.exit(0 if result.wasSuccessful() and result.testsRun > 0 else 1)
