"""Exceptions raised at the public boundary.

Every error a user can cause with a file or a command-line value derives from
:class:`CdprError`; the CLI turns it into one line on stderr and exit code 2.
:class:`TimeLimitReached` is not an error but an interruption (exit code 3 in the CLI).
A run stopped by a fault outside it (a database that stays down, a full disk) raises a
:class:`ResumableError`: one line, exit code 75, and the same command resumes the run.
"""

import time

__all__ = [
    "CdprError",
    "RobotFileError",
    "StudyFileError",
    "WrenchSetFileError",
    "InputError",
    "TracerError",
    "TimeLimitReached",
    "check_deadline",
    "ResumableError",
    "WorkerError",
]


class CdprError(Exception):
    """Base class of the errors that describe bad input, not a bug."""


class InputError(CdprError, ValueError):
    """A value passed to the API or the CLI does not satisfy its contract."""


class RobotFileError(CdprError, ValueError):
    """A robot file cannot be read: names the file, the cable and the field."""


class StudyFileError(CdprError, ValueError):
    """A study file cannot be read: names the file and the key."""


class WrenchSetFileError(CdprError, ValueError):
    """A required-wrench-set file cannot be read: names the file and the key."""


class TracerError(RuntimeError):
    """A bug of the tracer, not of the input (e.g. a non-finite point): names the robot,
    the orientation and the height so that the case can be reproduced."""


class TimeLimitReached(BaseException):
    """A computation ran past its deadline (``deadline=`` of the evaluator, the CLI's
    ``--time-limit``).

    Like :class:`KeyboardInterrupt` it derives from :class:`BaseException`: it interrupts
    the work wherever it is raised (the CLI's alarm can raise it inside a cross-section),
    and no ``except Exception`` on the way may swallow it.  The computation it
    interrupts attaches what it had done as ``partial`` (e.g. the evaluator's
    :class:`~cdpr_design.workspace.evaluate.PartialWorkspace`) before letting it through.
    """

    def __init__(self, reason: str = "time limit reached", partial=None):
        super().__init__(reason)
        self.reason = reason
        self.partial = partial


def check_deadline(deadline: float | None, what: str = "") -> None:
    """Raise :class:`TimeLimitReached` when ``time.monotonic()`` is past ``deadline``
    (None: no deadline); ``what`` says what was being done."""
    if deadline is not None and time.monotonic() >= deadline:
        raise TimeLimitReached("time limit reached" + (f" {what}" if what else ""))


class ResumableError(RuntimeError):
    """A run stopped by a fault outside it (its storage unreachable, its disk full): its
    trials are safe, and running the same command again resumes it."""


class WorkerError(RuntimeError):
    """A worker process of a study ended with an error (its message was printed by it)."""
