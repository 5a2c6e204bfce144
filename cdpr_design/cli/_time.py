"""``--time-limit``: a deadline for the library, and two backstops for what it cannot check.

1. **Cooperative** (the normal path): the command passes the deadline to the library,
   which checks it where it is safe to stop (the evaluator before every cross-section,
   ``check --poses`` before every chunk of poses) and raises
   :class:`~cdpr_design.errors.TimeLimitReached` with what it had done.
2. **Alarm** (one long computation, e.g. a single cross-section): ``SIGALRM`` a little
   after the deadline raises the same exception in the main thread (Python runs a signal
   handler between bytecodes); the evaluator still attaches the heights it had finished.
   It raises only when the interrupted line is the toolkit's own code: inside a
   compiler's or a library's Python code (numba loading or dispatching a kernel) an
   exception can leave native state half updated, so there the alarm comes back every
   :data:`RETRY` seconds until the computation is back in the toolkit's code.
3. **Watchdog** (the last resort, if neither got through, e.g. a native call that does
   not return): a daemon thread ends the process with exit code 3 and a one-line reason
   a few seconds later.

Outside the main thread (no signals there) only the cooperative deadline applies.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path

from ..errors import TimeLimitReached

__all__ = ["time_limit", "Limit", "GRACE", "WATCHDOG", "RETRY"]

#: The alarm fires this fraction of the limit (at most 1 s) after the deadline, so that a
#: cooperative stop, which keeps the work done cleanly, comes first.
GRACE = 0.1
#: Seconds after the alarm when the watchdog ends the process.
WATCHDOG = 5.0
#: Seconds between alarms while the computation is outside the toolkit's code.
RETRY = 0.02
_PACKAGE = str(Path(__file__).resolve().parents[1])


class Limit:
    """The running limit: ``at``, the deadline (``time.monotonic()``; None without a
    limit), for the library; :meth:`commit` before writing the output files."""

    def __init__(self, at: float | None, armed: bool):
        self.at, self.armed = at, armed

    def commit(self) -> None:
        """Disarm the alarm: the work is done and its files are being written, and a file
        set half written is worse than a few more milliseconds (the watchdog stays)."""
        if self.armed:
            signal.setitimer(signal.ITIMER_REAL, 0)
            self.armed = False


@contextmanager
def time_limit(seconds: float | None):
    """Within the block, a :class:`Limit` (its ``at`` None without a limit) with the alarm
    and the watchdog armed; both disarmed on leaving it."""
    if seconds is None:
        yield Limit(None, False)
        return
    deadline = time.monotonic() + seconds
    alarm_at = seconds + min(1.0, GRACE * seconds)

    def on_alarm(signum, frame):
        if frame is not None and frame.f_code.co_filename.startswith(_PACKAGE):
            raise TimeLimitReached("time limit reached inside a computation")
        signal.setitimer(signal.ITIMER_REAL, RETRY)  # not here: in a library's code

    def watchdog():
        sys.stderr.write(
            f"cdpr-design: time limit of {seconds:g} s reached and the computation did not stop; "
            "exiting\n"
        )
        sys.stderr.flush()
        os._exit(3)

    try:
        previous = signal.signal(signal.SIGALRM, on_alarm)
    except ValueError:  # not the main thread
        previous = None
    if previous is not None:
        signal.setitimer(signal.ITIMER_REAL, alarm_at)
    dog = threading.Timer(alarm_at + WATCHDOG, watchdog)
    dog.daemon = True
    dog.start()
    limit = Limit(deadline, previous is not None)
    try:
        yield limit
    finally:
        dog.cancel()
        if previous is not None:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
