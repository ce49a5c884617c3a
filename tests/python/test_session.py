"""relact.open and a Session: facts, waits, lockstep time, errors (docs/scripting.md)."""
import os
import threading

import harness
from harness import TIMERS, TempDirTest

import relact


def timers(out, **kw):
    """The timers scenario without its rules and facts: the test is the strategy."""
    return relact.open(TIMERS, rules=False, facts=False, out=out, quiet=True, **kw)


class SessionTest(TempDirTest):
    def test_fact_adds_and_a_trailing_bang_removes(self):
        with timers(self.out) as s:
            s.fact("(on a b)")
            self.assertTrue(s.isTrue("(on a b)"))
            self.assertTrue(s.isTrue("on a b"))  # the thesis writes it without parentheses
            self.assertEqual(s.state(), ["(on a b)"])
            s.fact("(on a b)!")
            self.assertFalse(s.isTrue("(on a b)"))
            self.assertEqual(s.state(), [])

    def test_wait_for_activity_returns_each_new_state_in_simulated_time(self):
        with timers(self.out) as s:
            s.fact("(Timer a){ duration=0.5 }")
            self.assertEqual(s.waitForActivity("(Timer a)"), "(running Timer a)")
            self.assertAlmostEqual(s.time(), 0.01)
            self.assertEqual(s.waitForActivity("Timer a"), "(conv Timer a)")
            self.assertAlmostEqual(s.time(), 0.5)
            s.fact("(Timer a)!")
            self.assertIsNone(s.waitForActivity("(Timer a)"))  # its state fact went with it
            self.assertEqual(harness.added(s), ["(Timer a)", "(configure Timer a)",
                                                "(running Timer a)", "(conv Timer a)"])

    def test_lockstep_time_stands_still_while_the_script_does_not_wait(self):
        with timers(self.out) as s:
            s.fact("(Timer a){ duration=5 }")
            s.sleep(0.25)
            self.assertAlmostEqual(s.time(), 0.25)
            before = s.time()
            for _ in range(2000):
                s.isTrue("(conv Timer a)")
            self.assertEqual(s.time(), before)
            self.assertTrue(s.lockstep)

    def test_wait_for_returns_the_fact_that_holds_and_at_once_when_it_already_does(self):
        with timers(self.out) as s:
            s.fact("(Timer a){ duration=0.3 }")
            s.fact("(Timer b){ duration=0.2 }")
            self.assertEqual(s.waitFor("(conv Timer a)", "(conv Timer b)"), "(conv Timer b)")
            self.assertAlmostEqual(s.time(), 0.2)
            self.assertEqual(s.wait_for("(conv Timer b)"), "(conv Timer b)")
            self.assertAlmostEqual(s.time(), 0.2)
            self.assertEqual(s.waitFor("(conv Timer ?X)", "(nothing)"), "(conv Timer b)")

    def test_a_timeout_raises_and_the_kernel_goes_on(self):
        with timers(self.out) as s:
            with self.assertRaises(relact.Timeout) as caught:
                s.waitFor("(never)", timeout=0.5)
            self.assertIsInstance(caught.exception, TimeoutError)
            self.assertIn("(never)", str(caught.exception))
            self.assertAlmostEqual(s.time(), 0.5)
            s.fact("(Timer a){ duration=0.1 }")
            self.assertEqual(s.waitFor("(conv Timer a)"), "(conv Timer a)")

    def test_without_timeout_a_wait_ends_at_the_scenario_timeout(self):
        with timers(self.out) as s:  # kernel.timeout: 10
            with self.assertRaises(relact.Timeout):
                s.waitForActivity("(Timer nothing)")
            self.assertAlmostEqual(s.time(), 10.0)

    def test_interrupt_aborts_the_activities_and_the_script_goes_on(self):
        with timers(self.out) as s:
            s.fact("(Timer a){ duration=5 }")
            s.waitForActivity("(Timer a)")
            s.interrupt()
            self.assertEqual(s.waitForActivity("(Timer a)"), "(abort Timer a)")
            s.fact("(Timer b){ duration=0.1 }")
            self.assertEqual(s.waitFor("(conv Timer b)"), "(conv Timer b)")

    def test_scenario_rules_and_facts_run_unless_left_out(self):
        with relact.open(TIMERS, out=self.out, quiet=True) as s:
            self.assertEqual(s.waitFor("(conv Timer second)"), "(conv Timer second)")
            self.assertAlmostEqual(s.time(), 1.5)
            self.assertEqual(s.scenarioFacts(), ["(Timer first){ duration=0.5 }"])
        with timers(self.out) as s:
            self.assertEqual(s.state(), [])
            self.assertEqual(s.scenario_facts(), ["(Timer first){ duration=0.5 }"])

    def test_the_gil_is_released_while_waiting(self):
        # Another thread ends the main thread's wait: it can only run while the wait lets go of
        # the GIL (and, in lockstep, it sees time move only while the main thread waits).
        with timers(self.out) as s:
            def release():
                while s.time() < 1.0:
                    threading.Event().wait(0.001)
                s.fact("(released)")
            t = threading.Thread(target=release)
            t.start()
            # 1000 simulated seconds of a kernel without a world: a blink, unless the GIL is held
            self.assertEqual(s.waitFor("(released)", timeout=1000), "(released)")
            t.join()
            self.assertGreaterEqual(s.time(), 1.0)

    def test_realtime_advances_without_a_wait(self):
        with timers(self.out, clock="realtime") as s:
            self.assertFalse(s.lockstep)
            s.fact("(Timer a){ duration=0.1 }")
            self.assertEqual(s.waitFor("(conv Timer a)"), "(conv Timer a)")
            t = s.time()
            for _ in range(1000):  # no wait: the kernel ticks on its own
                if s.time() > t:
                    break
                threading.Event().wait(0.01)
            self.assertGreater(s.time(), t)

    def test_snake_case_names_are_the_thesis_names(self):
        S = relact.Session
        self.assertIs(S.is_true, S.isTrue)
        self.assertIs(S.wait_for_activity, S.waitForActivity)
        self.assertIs(S.wait_for, S.waitFor)
        self.assertIs(relact.activity_key, relact.activityKey)
        self.assertEqual(relact.activityKey('(KOMO){ specs="a.yaml" }'), "(KOMO)")
        self.assertEqual(relact.activityKey("Timer a"), "(Timer a)")

    def test_after_close_every_call_raises(self):
        s = timers(self.out)
        s.fact("(Timer a){ duration=5 }")
        s.waitForActivity("(Timer a)")
        s.close()
        s.close()  # idempotent
        self.assertTrue(s.closed)
        for call in (lambda: s.fact("(x)"), lambda: s.isTrue("(x)"), s.state,
                     lambda: s.waitFor("(x)"), lambda: s.sleep(1)):
            with self.assertRaises(relact.Error) as caught:
                call()
            self.assertIn("closed", str(caught.exception))


class BadInputTest(TempDirTest):
    def test_a_malformed_fact_raises_with_the_column_and_the_kernel_stays_usable(self):
        with timers(self.out) as s:
            with self.assertRaises(relact.InputError) as caught:
                s.fact("(conv KOMO")
            self.assertIsInstance(caught.exception, ValueError)
            message = str(caught.exception)
            self.assertIn('"(conv KOMO"', message)
            self.assertIn("column", message)
            for bad in (lambda: s.isTrue("(a b"), lambda: s.waitFor("(a){ x= }"),
                        lambda: s.waitForActivity("(Timer"), lambda: s.query("((")):
                with self.assertRaises(relact.InputError):
                    bad()
            self.assertEqual(s.state(), [])  # nothing went in
            s.fact("(Timer a){ duration=0.1 }")
            self.assertEqual(s.waitFor("(conv Timer a)"), "(conv Timer a)")

    def test_bad_wait_arguments_raise(self):
        with timers(self.out) as s:
            for bad in (lambda: s.waitFor(), lambda: s.sleep(-1),
                        lambda: s.waitFor("(x)", timeout=float("nan"))):
                with self.assertRaises(relact.InputError):
                    bad()
            s.sleep(0.1)
            self.assertAlmostEqual(s.time(), 0.1)

    def test_a_missing_scenario_raises_naming_the_file(self):
        missing = os.path.join(self.out, "nope.yaml")
        with self.assertRaises(relact.InputError) as caught:
            relact.open(missing, quiet=True)
        self.assertIn(missing, str(caught.exception))
        with timers(self.out) as s:  # the next one opens fine
            s.sleep(0.1)

    def test_an_invalid_scenario_raises_with_file_and_line(self):
        path = os.path.join(self.out, "bad.yaml")
        with open(path, "w") as f:
            f.write("name: bad\nkernel: { rate_hz: 100 }\nfactz: []\n")
        with self.assertRaises(relact.InputError) as caught:
            relact.open(path, quiet=True)
        self.assertIn(path + ":3", str(caught.exception))
        self.assertIn("factz", str(caught.exception))

    def test_plugin_path_may_be_one_folder_as_a_string(self):
        bundled = os.path.normpath(os.path.join(os.path.dirname(relact.__file__), "..", "..",
                                                "relact", "plugins"))
        saved = os.environ.get("RELACT_PLUGIN_PATH")
        os.environ["RELACT_PLUGIN_PATH"] = self.out  # no bundled plugins: Timer comes from the string
        try:
            with timers(self.out, plugin_path=bundled) as s:
                s.fact("(Timer a){ duration=0.2 }")
                self.assertEqual(s.waitFor("(conv Timer a)", timeout=1), "(conv Timer a)")
        finally:
            if saved is None:
                del os.environ["RELACT_PLUGIN_PATH"]
            else:
                os.environ["RELACT_PLUGIN_PATH"] = saved

    def test_wait_for_activity_after_wait_for_waits_for_the_next_change(self):
        with timers(self.out) as s:
            s.fact("(Timer a){ duration=0.2 }")
            self.assertEqual(s.waitFor("(conv Timer a)"), "(conv Timer a)")
            # The script has seen (conv Timer a): it is not news to waitForActivity.
            with self.assertRaises(relact.Timeout):
                s.waitForActivity("(Timer a)", timeout=0.3)
            s.fact("(Timer b){ duration=0.2 }")
            self.assertEqual(s.waitFor("(running Timer b)"), "(running Timer b)")
            self.assertEqual(s.waitForActivity("(Timer b)"), "(conv Timer b)")

    def test_an_unknown_clock_raises(self):
        with self.assertRaises(relact.InputError) as caught:
            relact.open(TIMERS, clock="fast", quiet=True)
        self.assertIn("fast", str(caught.exception))


if __name__ == "__main__":
    harness.main("python session")
