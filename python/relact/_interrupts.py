"""Ctrl+C while sessions are open (docs/activities.md): the first one goes to the kernels as an
interrupt (every live activity's interruptHandler(2), ABORT by default) and the script goes on; a second
within 2 s closes every session (destructors run) and raises KeyboardInterrupt in the script.

The handler is installed only from the main thread and only over Python's default handler, so a
script's own SIGINT handler stays in charge.
"""
import signal
import threading
import time
import weakref

_sessions = weakref.WeakSet()
_previous = None
_last_interrupt = -1e9


def _on_sigint(signum, frame):
    global _last_interrupt, _previous
    if not _sessions:  # every session is gone (garbage collected): Ctrl+C as usual
        signal.signal(signal.SIGINT, _previous or signal.default_int_handler)
        _previous = None
        raise KeyboardInterrupt
    now = time.monotonic()
    second = now - _last_interrupt < 2.0
    _last_interrupt = now
    for session in list(_sessions):
        session.interrupt()
    if second:
        for session in list(_sessions):
            session.close()
        raise KeyboardInterrupt


def register(session):
    global _previous
    _sessions.add(session)
    if _previous is not None or threading.current_thread() is not threading.main_thread():
        return
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        _previous = signal.signal(signal.SIGINT, _on_sigint)


def unregister(session):
    global _previous
    _sessions.discard(session)
    if _sessions or _previous is None:
        return
    if threading.current_thread() is threading.main_thread() and \
            signal.getsignal(signal.SIGINT) is _on_sigint:
        signal.signal(signal.SIGINT, _previous)
        _previous = None
