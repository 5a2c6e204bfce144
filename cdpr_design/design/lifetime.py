"""What a run holds while it lives: the lock of its results folder, and children that die with it.

A results folder belongs to one run at a time.  :class:`FolderLock` is an exclusive
``flock`` on ``out/.lock``, taken by ``optimise`` (and ``refine``) before anything in the
folder changes; a second run on the same folder is refused with one line.  Its open file is
passed on to every worker process the run starts (:meth:`FolderLock.for_child`), so the
kernel releases the lock only when the run's last worker has exited: a run that holds it
knows that no process of an earlier run on the folder can still write to it, whatever state
the earlier run died in.

Every child a run starts (its workers, and each worker's evaluation process) asks the kernel
to kill it when its parent dies (:func:`die_with_parent`, Linux ``PR_SET_PDEATHSIG``): a
``kill -9`` of ``optimise`` alone, as a user kills it, leaves no orphan behind.
"""

from __future__ import annotations

import ctypes
import errno
import fcntl
import os
import signal
import socket
import sys
import time
from pathlib import Path

from ..errors import InputError

__all__ = ["FolderLock", "die_with_parent", "LOCK_NAME"]

#: The lock file of a results folder.
LOCK_NAME = ".lock"
_PR_SET_PDEATHSIG = 1


class FolderLock:
    """The exclusive lock of the results folder ``out`` (``out/.lock``), held by one run.

    ``acquire`` raises :class:`~cdpr_design.errors.InputError` naming the run that holds
    it (its pid and host, read from the file) when another run does.  The lock is released
    when this process and every child given :meth:`for_child` have closed it or exited.
    """

    def __init__(self, out):
        self.path = Path(out) / LOCK_NAME
        self.fd: int | None = None

    def acquire(self) -> "FolderLock":
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").split()
            os.close(fd)
            if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise InputError(f"{self.path}: cannot lock the results folder ({exc.strerror})") from None
            who = f" (pid {holder[0]} on {holder[1]})" if len(holder) >= 2 else ""
            raise InputError(f"{self.path.parent} is in use by another run{who}; "
                             "wait for it to end or use another --out") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()} {socket.gethostname()} {time.strftime('%Y-%m-%dT%H:%M:%S')}\n".encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None

    def __enter__(self) -> "FolderLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()

    def for_child(self) -> "_InheritedFd":
        """A token to pass in a child process's arguments (``multiprocessing`` spawn): the
        child receives this lock's open file, and the lock stays held while the child lives."""
        assert self.fd is not None, "the lock is not held"
        return _InheritedFd(self.fd)


class _InheritedFd:
    """An open file handed to a spawned child: pickled while the child starts, it has
    ``multiprocessing`` pass the descriptor on (``reduction.DupFd``)."""

    def __init__(self, fd: int):
        self.fd = fd

    def __reduce__(self):
        from multiprocessing import reduction

        return _rebuild, (reduction.DupFd(self.fd),)


def _rebuild(dup) -> int:
    return dup.detach()


def die_with_parent(parent_pid: int) -> None:
    """Have the kernel kill this process (SIGKILL) when its parent exits; exit at once if the
    parent ``parent_pid`` is already gone.  Linux only; elsewhere nothing happens."""
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # no prctl: the child may outlive a killed parent
        return
    if os.getppid() != parent_pid:  # the parent died before the call above
        os._exit(1)
