"""relact for scripts: a scenario's kernel, driven from Python (thesis §5.2).

    import relact
    with relact.open("configs/experiment/normal.yaml", rules=False, facts=False) as s:
        s.fact('(KOMO){ specs="../komo/reach_objA.yaml" }')
        print(s.waitForActivity("(KOMO)"))      # (running KOMO)

The reference is docs/scripting.md.
"""
import os as _os

from . import _interrupts
from ._relact import Kernel as _Kernel
from ._relact import _set_exception_types
from ._relact import activity_key


class Error(Exception):
    """A relact error: the message is the kernel's."""


class InputError(Error, ValueError):
    """Bad input: a malformed fact, a scenario that is missing or invalid (file:line:col)."""


class Timeout(Error, TimeoutError):
    """A wait ran past its timeout (kernel seconds) or past the scenario's kernel.timeout."""


_set_exception_types(Error, InputError, Timeout)

activityKey = activity_key

_HERE = _os.path.dirname(_os.path.abspath(__file__))


def _plugin_folders(extra):
    env = _os.environ.get("RELACT_PLUGIN_PATH")
    # The build tree (and an installation) has lib/python/relact/ next to lib/relact/plugins/.
    bundled = env if env else _os.path.normpath(_os.path.join(_HERE, "..", "..", "relact", "plugins"))
    if not _os.path.isdir(bundled):
        raise Error(f"relact: the plugin folder {bundled} does not exist "
                    "(set RELACT_PLUGIN_PATH to the folder of the bundled plugins)")
    # One folder may be given as a string or path: it is not a list of one-letter folders.
    if isinstance(extra, (str, bytes, _os.PathLike)):
        extra = [extra]
    return [bundled] + [_os.fsdecode(p) for p in (extra or [])]


class Session:
    """A scenario's kernel running in the background. Use relact.open() to make one."""

    def __init__(self, scenario, clock=None, rules=True, facts=True, out=".", quiet=False,
                 plugin_path=None):
        self._kernel = _Kernel(str(scenario), clock, rules, facts, str(out),
                               _plugin_folders(plugin_path), quiet)
        self.scenario = str(scenario)
        _interrupts.register(self)

    # -- changing and reading the relational state -------------------------------------------
    def fact(self, text):
        """Adds a fact, or removes it with a trailing '!'. Takes effect at the next tick."""
        self._kernel.fact(text)

    def isTrue(self, text):
        """True when a fact matching `text` holds ("conv KOMO" means "(conv KOMO)")."""
        return self._kernel.is_true(text)

    def query(self, pattern):
        """The facts matching a pattern with variables ?X or wildcards _, with parameters."""
        return self._kernel.query(pattern)

    def state(self):
        """Every fact, sorted, as text."""
        return self._kernel.facts()

    def origin(self, text):
        """The share name of the kernel that shared this fact (docs/sharing.md); None when the
        fact is this session's own or does not hold."""
        return self._kernel.origin(text) or None

    def activityState(self, activity):
        """The activity's state fact now, e.g. '(conv KOMO)'; None when it does not run."""
        return self._kernel.activity_state(activity)

    # -- waiting: the kernel advances (in lockstep: only) while the script waits ------------------
    def waitForActivity(self, activity, timeout=None):
        """Waits until the activity's state fact changes; returns the new one (None if gone).

        A change counts when it came after the script last looked at that activity (its last
        fact() on it or waitForActivity for it). timeout: kernel seconds; None: until the
        scenario's kernel.timeout. Raises relact.Timeout.
        """
        return self._kernel.wait_for_activity(activity, timeout)

    def waitFor(self, *texts, timeout=None):
        """Waits until one of the facts holds; returns the first that does, with parameters."""
        return self._kernel.wait_for(list(texts), timeout)

    def sleep(self, seconds):
        """Lets `seconds` of kernel time pass (the RAP's wait)."""
        self._kernel.sleep(seconds)

    def time(self):
        """Kernel time in seconds: simulated in lockstep, since the start in realtime."""
        return self._kernel.time()

    # -- history, interrupts, closing ------------------------------------------------------
    def events(self):
        """Every change so far as (time, 'add' or 'del', fact), in order."""
        return self._kernel.events()

    def scenarioFacts(self):
        """The scenario's `facts:` as text (also when opened with facts=False)."""
        return self._kernel.scenario_facts()

    def interrupt(self):
        """What Ctrl+C does: interruptHandler(2) of every live activity (ABORT by default)."""
        self._kernel.interrupt()

    @property
    def lockstep(self):
        return self._kernel.lockstep

    @property
    def closed(self):
        return self._kernel.closed

    def close(self):
        """Stops the kernel; every activity is destroyed (destructors run). Idempotent."""
        self._kernel.close()
        _interrupts.unregister(self)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        return f"<relact.Session {self.scenario!r} t={self.time():.3f}{' closed' if self.closed else ''}>"

    # snake_case names of the thesis's camelCase ones
    is_true = isTrue
    activity_state = activityState
    wait_for_activity = waitForActivity
    wait_for = waitFor
    scenario_facts = scenarioFacts


def open(scenario, clock=None, *, rules=True, facts=True, out=".", quiet=False, plugin_path=None):
    """Loads a scenario and runs its kernel in the background; returns a Session.

    clock: "lockstep" or "realtime" (default: the scenario's kernel.clock). rules / facts:
    whether the scenario's rules and initial facts are loaded (a script that is the strategy
    leaves them out). out: where activities write (KOMO's trajectory.dat). quiet: no kernel log
    on stderr. plugin_path: an extra plugin folder, or a list of them. Raises relact.InputError for a bad scenario.
    """
    return Session(scenario, clock, rules, facts, out, quiet, plugin_path)


__all__ = ["open", "Session", "Error", "InputError", "Timeout", "activityKey", "activity_key"]
