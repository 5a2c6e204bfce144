"""What a run holds while it lives: the lock of its results folder, and children that die with it.

A results folder belongs to one run at a time on each machine.  :class:`FolderLock` takes
two ``flock`` locks before anything in the folder changes: ``out/.lock.HOST``, exclusive
(this machine's runs), and ``out/.lock``, exclusive for a run on the folder's journal and
shared for a run on an RDB storage (``--storage``), whose machines may share one folder on
a shared file system.  A second run on the folder from the same machine, or a journal run
beside any other, is refused with one line.  The open files are passed on to every worker
process the run starts (:meth:`FolderLock.for_child`), so the kernel releases the locks
only when the run's last worker has exited: a run that holds them knows that no process of
an earlier run of this machine on the folder can still write to it, whatever state the
earlier run died in.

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

#: The lock file of a results folder (this machine's: LOCK_NAME + "." + host name).
LOCK_NAME = ".lock"
_PR_SET_PDEATHSIG = 1


class FolderLock:
    """The locks of the results folder ``out`` held by one run (module docstring);
    ``shared``: the run's storage is an RDB that other machines' runs on the folder share.

    ``acquire`` raises :class:`~cdpr_design.errors.InputError` naming the run that holds
    the folder (its pid and host, read from the lock file) when another run does.  The locks
    are released when this process and every child given :meth:`for_child` have closed them
    or exited.
    """

    def __init__(self, out, shared: bool = False):
        self.out = Path(out)
        self.path = self.out / LOCK_NAME
        self.host_path = self.out / f"{LOCK_NAME}.{socket.gethostname()}"
        self.shared = shared
        self.fds: list[int] = []

    def acquire(self) -> "FolderLock":
        try:
            self.out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(
                f"{self.out}: cannot make the results folder ({exc.strerror or exc})"
            ) from None
        try:
            self._take(self.host_path, fcntl.LOCK_EX)
            self._take(self.path, fcntl.LOCK_SH if self.shared else fcntl.LOCK_EX)
        except BaseException:
            self.release()
            raise
        holder = (
            f"{os.getpid()} {socket.gethostname()} {time.strftime('%Y-%m-%dT%H:%M:%S')}\n".encode()
        )
        for fd in self.fds[
            : 1 if self.shared else 2
        ]:  # a shared lock has no single holder to name
            os.ftruncate(fd, 0)
            os.pwrite(fd, holder, 0)
        return self

    def _take(self, path: Path, how: int) -> None:
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise InputError(
                f"{path}: cannot lock the results folder ({exc.strerror or exc})"
            ) from None
        try:
            fcntl.flock(fd, how | fcntl.LOCK_NB)
        except OSError as exc:
            holder = os.pread(fd, 200, 0).decode("utf-8", "replace").split()
            os.close(fd)
            if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise InputError(
                    f"{path}: cannot lock the results folder ({exc.strerror})"
                ) from None
            # this machine's runs are refused by the host's lock; the folder's refuses another
            # machine's, and names it only when it holds the lock alone (a journal run)
            who = "another run" if path == self.host_path else "a run on another machine"
            if len(holder) >= 2 and (path == self.host_path or how == fcntl.LOCK_SH):
                who += f" (pid {holder[0]} on {holder[1]})"
            raise InputError(
                f"{self.out} is in use by {who}; wait for it to end or use another --out"
            ) from None
        self.fds.append(fd)

    def release(self) -> None:
        for fd in self.fds:
            os.close(fd)
        self.fds = []

    def __enter__(self) -> "FolderLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()

    def for_child(self) -> tuple:
        """Tokens to pass in a child process's arguments (``multiprocessing`` spawn): the
        child receives this lock's open files, and the locks stay held while the child lives."""
        assert self.fds, "the lock is not held"
        return tuple(_InheritedFd(fd) for fd in self.fds)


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
