"""relact.open sessions share facts as `relact run` does (docs/sharing.md), over Cyclone DDS on
the loopback interface only: with a `relact run` process, and between two sessions."""
import os
import subprocess
import tempfile
import time

import harness
from harness import CONFIGS, TempDirTest

import relact

RELACT = os.environ.get("RELACT_BINARY") or os.path.normpath(
    os.path.join(os.path.dirname(relact.__file__), "..", "..", "..", "bin", "relact"))
PERCEPTION = os.path.join(CONFIGS, "sharing", "perception.yaml")


def use_loopback_cyclone():
    """docs/sharing.md's loopback configuration (unicast to 127.0.0.1, no multicast), and a
    partition of this process's own."""
    with open(os.path.join(harness.SOURCE, "docs", "sharing.md")) as f:
        docs = f.read()
    start = docs.index("```xml\n", docs.index("<!-- loopback configuration")) + len("```xml\n")
    folder = tempfile.mkdtemp(prefix="relact-python-share-")
    config = os.path.join(folder, "cyclonedds.xml")
    with open(config, "w") as f:
        f.write(docs[start:docs.index("```", start)])
    os.environ["CYCLONEDDS_URI"] = "file://" + config
    os.environ["RELACT_SHARE_PARTITION"] = f"relact-python-{os.getpid()}-{time.time_ns()}"


def scenario(folder, name, share):
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        f.write(f"name: {name}\nkernel: {{ clock: realtime, timeout: 0 }}\n"
                f"share: {{ domain: 7, lease: 2, {share} }}\n")
    return path


def until_gone(session, fact, seconds=10):
    """Lets kernel time pass until `fact` no longer holds; False if it still does."""
    for _ in range(int(seconds / 0.05)):
        if not session.isTrue(fact):
            return True
        session.sleep(0.05)
    return False


class ShareTest(TempDirTest):
    def test_a_session_takes_a_relact_run_kernels_facts_and_gives_it_its_goal(self):
        script = scenario(self.out, "script",
                          'publish: ["(reached _)"], subscribe: ["(pose _)", "(on _ _)"]')
        perception = subprocess.Popen([RELACT, "run", PERCEPTION, "--quiet", "--out", self.out],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        try:
            with relact.open(script, quiet=True) as s:
                self.assertEqual(s.waitFor("(on objA table)", timeout=20), "(on objA table)")
                self.assertEqual(s.origin("(on objA table)"), "perception")
                self.assertIn("pos=[", s.waitFor("(pose objA)", timeout=5))
                s.fact("(reached objA)")
                self.assertIsNone(s.origin("(reached objA)"))
                _, err = perception.communicate(timeout=20)
                self.assertEqual(perception.returncode, 0, err)  # its goal: (reached objA)
                self.assertTrue(until_gone(s, "(on objA table)"))
                self.assertFalse(s.isTrue("(pose objA)"))
        finally:
            if perception.poll() is None:
                perception.kill()
                perception.wait()

    def test_two_sessions_share_parameters_and_removals(self):
        a = relact.open(scenario(self.out, "a", 'publish: ["(pose _)"]'), quiet=True)
        with relact.open(scenario(self.out, "b", 'subscribe: ["(pose _)"]'), quiet=True) as b:
            a.fact("(pose objB){ pos=[1, 2, 3] }")
            a.fact("(other objB)")
            self.assertEqual(b.waitFor("(pose objB)", timeout=10), "(pose objB){ pos=[1, 2, 3] }")
            self.assertEqual(b.origin("(pose objB)"), "a")
            self.assertFalse(b.isTrue("(other objB)"))
            a.fact("(pose objB)!")
            self.assertTrue(until_gone(b, "(pose objB)"))
            a.fact("(pose objC){ pos=[0, 0, 1] }")
            b.waitFor("(pose objC)", timeout=10)
            a.close()  # a closed session takes its facts with it
            self.assertTrue(until_gone(b, "(pose objC)"))


if __name__ == "__main__":
    use_loopback_cyclone()
    harness.main("share")
