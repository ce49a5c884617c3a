"""Ctrl+C (a real SIGINT) reaching the kernel from a script (SPEC §4): the first one aborts
KOMO while it plans (interrupt.yaml's slow plan) and the script goes on; a second within 2 s
closes the session and raises KeyboardInterrupt."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import harness
from harness import STRATEGIES, TempDirTest, experiment

CHILD = textwrap.dedent("""
    import sys
    import relact
    scenario, out = sys.argv[1:3]
    with relact.open(scenario, rules=False, facts=False, out=out, quiet=True) as s:
        s.fact(s.scenarioFacts()[0])
        print(s.waitForActivity("(KOMO)"), flush=True)
        print(s.waitForActivity("(KOMO)"), flush=True)
        print("kernel goes on:", s.isTrue("(abort KOMO)"), flush=True)
        try:
            s.waitFor("(conv runTrajectory)", timeout=1e6)
        except KeyboardInterrupt:
            print("KeyboardInterrupt, closed:", s.closed, flush=True)
            raise
""")


class Child:
    """A Python child whose output lines are collected as they come."""

    def __init__(self, args):
        # SIGINT as at a terminal, even when the test itself was started with it ignored.
        self.p = subprocess.Popen([sys.executable, "-u"] + args, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True,
                                  preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        self.lines = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.p.stdout:
            self.lines.append(line.rstrip("\n"))

    def wait_line(self, text, seconds=60):
        """The first line containing text; None if none came (a generous bound, not a measure)."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            found = next((l for l in self.lines if text in l), None)
            if found is not None or self.p.poll() is not None and not self.reader.is_alive():
                return found
            time.sleep(0.01)
        return None

    def finish(self, seconds=60):
        self.p.wait(seconds)
        self.reader.join(seconds)
        return self.p.returncode, "\n".join(self.lines), self.p.stderr.read()


class InterruptTest(TempDirTest):
    def test_first_ctrl_c_aborts_komo_and_a_second_closes_the_session(self):
        child = Child(["-c", CHILD, experiment("interrupt"), self.out])
        self.assertIsNotNone(child.wait_line("(running KOMO)"), child.lines)
        time.sleep(0.2)
        child.p.send_signal(signal.SIGINT)
        self.assertIsNotNone(child.wait_line("(abort KOMO)"), child.lines)
        self.assertIsNotNone(child.wait_line("kernel goes on: True"), child.lines)
        # Two Ctrl+C within 2 s; repeated in case a loaded machine stretched the gap.
        while child.p.poll() is None:
            child.p.send_signal(signal.SIGINT)
            time.sleep(0.3)
        code, out, err = child.finish()
        self.assertEqual(code, -signal.SIGINT, out + err)  # KeyboardInterrupt: as killed by it
        self.assertIn("KeyboardInterrupt, closed: True", out)
        self.assertNotIn("(conv KOMO)", out)
        self.assertFalse(os.path.exists(os.path.join(self.out, "trajectory.dat")))

    def test_algorithm_5_1_reports_the_interruption(self):
        script = os.path.join(STRATEGIES, "algorithm_5_1.py")
        child = Child([script, experiment("interrupt"), "--out", self.out, "--quiet"])
        self.assertIsNotNone(child.wait_line("(running KOMO)"), child.lines)
        time.sleep(0.2)
        child.p.send_signal(signal.SIGINT)
        code, out, err = child.finish()
        self.assertEqual(code, 1, out + err)
        self.assertIn("interrupted: Der Vorgang wurde mit Ctrl+C unterbrochen. (abort KOMO)", out)
        self.assertFalse(os.path.exists(os.path.join(self.out, "trajectory.dat")))


if __name__ == "__main__":
    harness.main("python interrupt")
