"""Where a study lives: its optuna storage, opened with the study's sampler and pruner.

The default storage is a journal file in the results folder (``study.journal``; no
server needed); ``--storage postgresql://...`` (any optuna RDB URL) shares one study
between workers on many machines.  optuna is imported only when a storage is opened.

What the storages add to optuna's, so that no trial is lost to a fault:

- **Owners.**  Every trial a worker runs names it from the instant it is created (in the
  same write: ``worker`` = ``host:pid``, ``results_folder`` = ``host:/path``), or right
  after it is taken from the queue; a resume knows which trials were its folder's.
- **The journal** is locked with ``flock`` (released by the kernel when a writer dies: no
  stale lock file to wait out), and a record that cannot be written whole (disk full) is cut
  off again, so the file stays readable.
- **An RDB storage** rides out a lost connection (a server restart): each operation is
  retried until :data:`OUTAGE_SECONDS` pass, then :class:`StorageOutage` stops the worker
  with one line; a trial created twice by a retried write is found by its token, not made
  twice.  A trial whose worker stopped sending heartbeats is failed (optuna's heartbeat),
  and so is one that never sent any (its worker died while the trial was being created or
  taken from the queue): RUNNING without a heartbeat for longer than the grace period.
- **Retries.**  A failed trial is enqueued again exactly once (``retry_of``,
  :func:`requeue_failed`): the check and the enqueue are one step under a lock shared by
  every process of the study (the journal's lock; a PostgreSQL advisory lock).
"""

from __future__ import annotations

import contextlib
import copy
import fcntl
import functools
import os
import socket
import sys
import threading
import time
import uuid
import warnings
from datetime import datetime
from pathlib import Path

from ..errors import InputError, ResumableError
from .config import StudyConfig

__all__ = [
    "open_study",
    "storage",
    "sampler",
    "retry_failed",
    "requeue_failed",
    "fail_trial",
    "results_id",
    "StorageOutage",
    "HEARTBEAT_SECONDS",
    "STORAGE_ATTEMPTS",
    "OUTAGE_SECONDS",
    "JOURNAL_LOCK",
]

HEARTBEAT_SECONDS = 20  # RDB storages: a trial without a heartbeat for 3x this is failed
STORAGE_ATTEMPTS = 3  # opening a new RDB storage (its tables are created by the first worker)
#: How long a worker waits for a lost RDB connection to come back before it stops [s].
OUTAGE_SECONDS = 600.0
#: The journal's lock file, in the results folder.
JOURNAL_LOCK = ".journal.lock"
#: The system attribute that names a trial's creation, so that a creation retried after a
#: lost connection finds the trial the first attempt made.
_TOKEN = "cdpr_design:create"
#: A PostgreSQL advisory lock key (two int4): "CDPR", retries.
_ADVISORY_KEY = (0x43445052, 1)


class StorageOutage(ResumableError):
    """The study's storage stayed unreachable for :data:`OUTAGE_SECONDS`."""


def results_id(out: Path) -> str:
    """The results folder as the trials name it: ``host:/absolute/path``."""
    return f"{socket.gethostname()}:{Path(out).resolve()}"


def _worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _owner_attrs(results: str) -> dict:
    return {"worker": _worker_name(), "results_folder": results}


def _running_template(results: str):
    """The template of a trial created for a worker: RUNNING, its owner named."""
    from optuna.trial import FrozenTrial, TrialState

    return FrozenTrial(
        number=-1,
        state=TrialState.RUNNING,
        value=None,
        values=None,
        datetime_start=datetime.now(),
        datetime_complete=None,
        params={},
        distributions={},
        user_attrs=_owner_attrs(results),
        system_attrs={},
        intermediate_values={},
        trial_id=-1,
    )


# -- the journal ------------------------------------------------------------------------
def _flock_lock_class():
    from optuna.storages.journal._file import BaseJournalFileLock

    class FlockLock(BaseJournalFileLock):
        """The journal's lock: ``flock`` on a file next to it, re-entrant in the thread that
        holds it (the retry lock holds it around an enqueue, which takes it again)."""

        def __init__(self, path: str):
            self._path = path
            self._thread_lock = threading.RLock()
            self._depth = 0
            self._fd = None

        def acquire(self) -> bool:
            self._thread_lock.acquire()
            if self._depth == 0:
                try:
                    fd = os.open(self._path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
                    fcntl.flock(fd, fcntl.LOCK_EX)
                except BaseException:
                    self._thread_lock.release()
                    raise
                self._fd = fd
            self._depth += 1
            return True

        def release(self) -> None:
            self._depth -= 1
            if self._depth == 0:
                os.close(self._fd)  # closing the file drops the flock
                self._fd = None
            self._thread_lock.release()

    return FlockLock


def _journal_classes():
    import optuna
    from optuna.storages.journal import JournalFileBackend
    from optuna.trial import TrialState

    class Backend(JournalFileBackend):
        """optuna's file backend, with a record that fails to be written whole cut off again."""

        def append_logs(self, logs) -> None:
            import json

            with self._lock_held():
                text = "\n".join(json.dumps(log, separators=(",", ":")) for log in logs) + "\n"
                size = os.path.getsize(self._file_path)
                try:
                    with open(self._file_path, "ab") as fh:
                        fh.write(text.encode("utf-8"))
                        fh.flush()
                        os.fsync(fh.fileno())
                except OSError:
                    with contextlib.suppress(OSError):
                        os.truncate(
                            self._file_path, size
                        )  # a half-written record would end the journal
                    raise

        @contextlib.contextmanager
        def _lock_held(self):
            self._lock.acquire()
            try:
                yield
            finally:
                self._lock.release()

    class Journal(optuna.storages.JournalStorage):
        """The journal storage of a results folder: trials name their owner (module docstring)."""

        def __init__(self, backend, results: str):
            super().__init__(backend)
            self._results = results

        def create_new_trial(self, study_id, template_trial=None):
            return super().create_new_trial(
                study_id, template_trial or _running_template(self._results)
            )

        def set_trial_state_values(self, trial_id, state, values=None):
            taken = super().set_trial_state_values(trial_id, state, values)
            if (
                taken and state == TrialState.RUNNING
            ):  # taken from the queue: name the owner at once
                for key, value in _owner_attrs(self._results).items():
                    self.set_trial_user_attr(trial_id, key, value)
            return taken

        @contextlib.contextmanager
        def mutex(self):
            self._backend._lock.acquire()
            try:
                yield
            finally:
                self._backend._lock.release()

    return Backend, Journal


# -- RDB storages -----------------------------------------------------------------------
def _transient(exc: BaseException) -> bool:
    """Whether ``exc`` is a lost or refused database connection (worth retrying), or the
    session's transaction that such a loss left invalid (retried after a rollback)."""
    import optuna
    from sqlalchemy import exc as sa

    cause = exc.__cause__ if isinstance(exc, optuna.exceptions.StorageInternalError) else exc
    return isinstance(
        cause, (sa.OperationalError, sa.InterfaceError, sa.PendingRollbackError)
    ) or (isinstance(cause, sa.DBAPIError) and cause.connection_invalidated)


_patience = threading.local()


def _patiently(fn, *args, what: str = "the storage", recover=None, reset=None, **kwargs):
    """``fn(*args, **kwargs)``, retried while the database connection is lost, for at most
    :data:`OUTAGE_SECONDS` (one line on stderr when it is lost, one when it is back).

    ``recover(exc)``, after a lost connection, tells whether the lost attempt took effect
    after all: it is called before each new attempt (``exc`` None) and when a new attempt
    fails otherwise (``exc`` that error); a value other than None is the call's result.
    ``reset()``, after each lost attempt, discards the session the loss left invalid.
    Nested calls are retried by the outermost one only."""
    if getattr(_patience, "active", False):
        return fn(*args, **kwargs)
    _patience.active = True
    try:
        lost, delay = None, 0.25
        while True:
            try:
                if (
                    lost is not None
                    and recover is not None
                    and (found := recover(None)) is not None
                ):
                    result = found
                    break
                try:
                    result = fn(*args, **kwargs)
                except Exception as exc:
                    if (
                        lost is None
                        or recover is None
                        or _transient(exc)
                        or (found := recover(exc)) is None
                    ):
                        raise
                    result = found
                break
            except Exception as exc:  # only a lost connection is retried
                if not _transient(exc):
                    raise
                if reset is not None:
                    with contextlib.suppress(Exception):
                        reset()
                now = time.monotonic()
                if lost is None:
                    lost = now
                    print(
                        f"{what} unreachable ({_first_line(exc)}); retrying for up to "
                        f"{OUTAGE_SECONDS:g} s",
                        file=sys.stderr,
                        flush=True,
                    )
                elif now - lost > OUTAGE_SECONDS:
                    raise StorageOutage(
                        f"{what} unreachable for {OUTAGE_SECONDS:g} s ({_first_line(exc)}); "
                        "run the same command to resume"
                    ) from None
                time.sleep(delay)
                delay = min(2 * delay, 5.0)
        if lost is not None:
            print(
                f"{what} reachable again after {time.monotonic() - lost:.1f} s",
                file=sys.stderr,
                flush=True,
            )
        return result
    finally:
        _patience.active = False


def _first_line(exc: BaseException) -> str:
    cause = exc.__cause__ or exc
    text = str(getattr(cause, "orig", None) or cause).strip().splitlines()
    return f"{type(cause).__name__}: {text[0]}" if text else type(cause).__name__


#: RDBStorage methods retried while the connection is lost (public, and those the
#: cached storage optuna wraps it in calls).
_PATIENT = (
    "create_new_study",
    "delete_study",
    "set_study_user_attr",
    "set_study_system_attr",
    "get_study_id_from_name",
    "get_study_name_from_id",
    "get_study_directions",
    "get_study_user_attrs",
    "get_study_system_attrs",
    "get_all_studies",
    "set_trial_param",
    "_set_trial_param",
    "get_trial_id_from_study_id_trial_number",
    "get_trial_number_from_id",
    "get_trial_param",
    "set_trial_intermediate_value",
    "set_trial_user_attr",
    "set_trial_system_attr",
    "get_trial",
    "get_all_trials",
    "_get_trials",
    "get_n_trials",
    "get_best_trial",
    "_get_best_trial_id",
    "record_heartbeat",
)


def _rdb_class():
    import optuna
    from optuna.storages import RDBStorage
    from optuna.trial import TrialState

    class Patient(RDBStorage):
        """optuna's RDB storage, patient with lost connections and strict with silent trials
        (module docstring)."""

        def __init__(self, url: str, results: str, **kwargs):
            self._results = results
            self._silent_since: dict[int, float] = {}
            super().__init__(url, engine_kwargs={"pool_pre_ping": True}, **kwargs)

        def __getstate__(self):
            state = super().__getstate__()
            state.pop("_silent_since", None)
            return state

        def __setstate__(self, state):
            super().__setstate__(state)
            self._silent_since = {}

        def _create_new_trial(self, study_id, template_trial=None):
            template = (
                copy.deepcopy(template_trial)
                if template_trial is not None
                else _running_template(self._results)
            )
            token = uuid.uuid4().hex
            template.system_attrs = {**template.system_attrs, _TOKEN: token}

            def made_before(_):  # the lost attempt's commit may have reached the server
                for t in RDBStorage.get_all_trials(self, study_id, deepcopy=False):
                    if t.system_attrs.get(_TOKEN) == token:
                        return t
                return None

            return _patiently(super()._create_new_trial, study_id, template, recover=made_before)

        def set_trial_state_values(self, trial_id, state, values=None):
            def done_before(exc):  # "already finished": the lost attempt made this very update
                if not isinstance(exc, optuna.exceptions.UpdateFinishedTrialError):
                    return None
                return True if RDBStorage.get_trial(self, trial_id).state == state else None

            taken = _patiently(
                super().set_trial_state_values, trial_id, state, values, recover=done_before
            )
            if (
                taken and state == TrialState.RUNNING
            ):  # taken from the queue: name the owner at once
                for key, value in _owner_attrs(self._results).items():
                    self.set_trial_user_attr(trial_id, key, value)
            return taken

        def _get_stale_trial_ids(self, study_id: int) -> list[int]:
            """optuna's stale trials, and RUNNING trials that have sent no heartbeat while this
            process watched them for longer than the grace period."""
            stale = set(_patiently(super()._get_stale_trial_ids, study_id))
            now = time.monotonic()
            silent = set(_patiently(self._silent_trial_ids, study_id))
            for tid in list(self._silent_since):
                if tid not in silent:
                    del self._silent_since[tid]
            for tid in silent:
                if now - self._silent_since.setdefault(tid, now) > self.grace_period:
                    stale.add(tid)
            return sorted(stale)

        def _silent_trial_ids(self, study_id: int) -> list[int]:
            from optuna.storages._rdb import models

            with self.scoped_session() as session:
                rows = (
                    session.query(models.TrialModel.trial_id)
                    .outerjoin(
                        models.TrialHeartbeatModel,
                        models.TrialHeartbeatModel.trial_id == models.TrialModel.trial_id,
                    )
                    .filter(
                        models.TrialModel.study_id == study_id,
                        models.TrialModel.state == TrialState.RUNNING,
                        models.TrialHeartbeatModel.trial_heartbeat_id.is_(None),
                    )
                    .all()
                )
                session.commit()
            return [r[0] for r in rows]

        @contextlib.contextmanager
        def mutex(self):
            """A lock held across the study's processes (PostgreSQL: an advisory lock;
            other databases: none)."""
            if self.engine.dialect.name != "postgresql":
                yield
                return
            from sqlalchemy import text

            def lock():
                conn = self.engine.connect()
                try:
                    conn.execute(
                        text("SELECT pg_advisory_lock(:a, :b)"), dict(zip("ab", _ADVISORY_KEY))
                    )
                except BaseException:
                    conn.close()
                    raise
                return conn

            conn = _patiently(lock)
            try:
                yield
            finally:
                with contextlib.suppress(Exception):  # a lost connection released it anyway
                    conn.execute(
                        text("SELECT pg_advisory_unlock(:a, :b)"), dict(zip("ab", _ADVISORY_KEY))
                    )
                conn.close()

    for name in _PATIENT:
        method = getattr(RDBStorage, name)
        setattr(
            Patient,
            name,
            functools.wraps(method)(
                lambda self, *a, _m=method, **k: _patiently(
                    _m, self, *a, reset=self.scoped_session.remove, **k
                )
            ),
        )
    return Patient


@functools.cache
def _classes():
    backend, journal = _journal_classes()
    return backend, journal, _flock_lock_class(), _rdb_class()


def storage(url: str | None, out: Path, *, patient: bool = False):
    """The optuna storage at the RDB ``url``, or the journal file in ``out`` (None).

    ``patient``: a lost connection while the storage is opened is waited for (as in every
    later operation) instead of refused at once (:class:`~cdpr_design.errors.InputError`):
    for workers of a run whose storage has opened before.
    """
    import optuna

    backend, journal, flock, rdb = _classes()
    results = results_id(out)
    if url is None:
        path = Path(out) / "study.journal"
        _repair_journal(path)
        return journal(backend(str(path), lock_obj=flock(str(Path(out) / JOURNAL_LOCK))), results)
    if not url.startswith(("postgresql", "mysql", "sqlite")):
        raise InputError(
            "--storage: expected an RDB URL (postgresql://..., mysql://..., "
            f"sqlite:///...), got {url!r}"
        )
    from sqlalchemy.exc import IntegrityError

    def open_rdb():
        with (
            warnings.catch_warnings()
        ):  # heartbeats are "experimental" in optuna, and we rely on them
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            return rdb(
                url,
                results,
                heartbeat_interval=HEARTBEAT_SECONDS,
                grace_period=3 * HEARTBEAT_SECONDS,
                heartbeat_stale_trial_callback=retry_failed,
            )

    for attempt in range(STORAGE_ATTEMPTS):
        try:
            return _patiently(open_rdb, what=f"--storage {url}") if patient else open_rdb()
        except StorageOutage:
            raise
        except (
            Exception
        ) as exc:  # sqlalchemy raises many types for a bad URL or a refused connection
            if isinstance(exc, IntegrityError) and attempt + 1 < STORAGE_ATTEMPTS:
                time.sleep(
                    1.0 + attempt
                )  # workers creating a new database's tables at the same instant
                continue
            raise InputError(
                f"--storage {url}: cannot open the storage ({type(exc).__name__}: "
                f"{str(exc).splitlines()[0] if str(exc) else ''})"
            ) from None


def _repair_journal(path: Path) -> None:
    """Cut a last line left unfinished by a killed writer (optuna would reject the file)."""
    if not path.exists() or path.stat().st_size == 0:
        return
    with open(path, "rb+") as fh:
        data = fh.read()
        if data.endswith(b"\n"):
            return
        cut = data.rfind(b"\n") + 1
        fh.truncate(cut)
    print(
        f"warning: {path}: removed an unfinished last record ({len(data) - cut} bytes)",
        file=sys.stderr,
    )


def sampler(config: StudyConfig, seed: int):
    import optuna

    if config.sampler == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if config.sampler == "cmaes":  # pruned trials are most of a pruned study: CMA-ES
        # ignores them by default and, with fewer complete trials than its population,
        # would never leave its first distribution; the option's "experimental" warning
        # is silenced
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            return optuna.samplers.CmaEsSampler(
                seed=seed, warn_independent_sampling=False, consider_pruned_trials=True
            )
    if config.sampler == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed)
    # multivariate TPE (one joint density over the parameters) with the constant liar, so
    # parallel workers do not sample next to each other's running trials
    return optuna.samplers.TPESampler(
        seed=seed, n_startup_trials=10, multivariate=True, constant_liar=True
    )


def open_study(
    config: StudyConfig,
    out: Path,
    storage_url: str | None,
    seed: int | None = None,
    *,
    patient: bool = False,
):
    """The optuna study of ``config`` in ``storage_url`` (default: the journal file in ``out``)."""
    import optuna

    from .pruning import make_pruner  # imports optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna.create_study(
        study_name=config.name,
        storage=storage(storage_url, out, patient=patient),
        sampler=sampler(config, config.seed if seed is None else seed),
        pruner=make_pruner(config),
        directions=config.directions,
        load_if_exists=True,
    )


def _backend(study):
    """The storage under optuna's cache layer."""
    return getattr(study._storage, "_backend", study._storage)


def fail_trial(study, trial) -> bool:
    """Mark a RUNNING trial failed; False if it had finished meanwhile (nothing changed)."""
    import optuna
    from optuna.trial import TrialState

    try:
        return bool(study._storage.set_trial_state_values(trial._trial_id, TrialState.FAIL))
    except optuna.exceptions.UpdateFinishedTrialError:
        return False


def requeue_failed(study, numbers=None) -> list[int]:
    """Enqueue each failed trial among ``numbers`` (default: every failed trial of the study)
    that has no retry yet, with its parameters (marked ``retry_of``); the numbers enqueued.

    Idempotent across processes: the check and the enqueue happen under the study's lock
    (the journal's lock, a PostgreSQL advisory lock), on trials read inside it.
    """
    from optuna.trial import TrialState

    mutex = getattr(_backend(study), "mutex", contextlib.nullcontext)
    with mutex():
        current = study.get_trials(deepcopy=False)
        retried = {t.user_attrs["retry_of"] for t in current if "retry_of" in t.user_attrs}
        wanted = current if numbers is None else [current[n] for n in numbers]
        done = []
        for t in wanted:
            if t.state == TrialState.FAIL and t.number not in retried:
                attrs = {
                    k: v
                    for k, v in t.user_attrs.items()
                    if k in ("m", "baseline", "fit_residual", "refined_from", "derived_baseline")
                }
                study.enqueue_trial(t.params, user_attrs={**attrs, "retry_of": t.number})
                retried.add(t.number)
                done.append(t.number)
    return done


def retry_failed(study, trial) -> None:
    """Enqueue a failed trial's parameters again, once (marked ``retry_of``); optuna's
    callback for a trial failed for a stopped heartbeat."""
    requeue_failed(study, [trial.number])
