"""Running a design study with optuna: workers, budget, resume, progress.

The study's results folder (``results/NAME`` by default) holds::

    study.toml          the study file the folder was made with (a resume must match it)
    orientations.toml   the orientation set, for ``cdpr-design volume --orientations``
    study.journal       the embedded optuna storage (a journal file; no server needed)
    trials/, slices/    the parquet trial log (see :mod:`cdpr_design.design.log`)

``--storage postgresql://...`` (any optuna RDB URL) shares one study between workers on
many machines, which may share one results folder (on a shared file system) or keep one
each; ``workers=K`` runs K local processes.

A results folder belongs to one run at a time on each machine, and a journal's folder to
one run (:class:`.lifetime.FolderLock`, inherited by the run's workers, which die with the
run): a second run is refused with one line.  Resume: the same call continues the study.
Holding the lock, a run knows that no process of an earlier run of this machine on the
folder lives, so the trials those left RUNNING are failed: every RUNNING trial of a journal
(it has no other writers), and on an RDB storage those named with this machine's folder
(:func:`.storage.results_id`) or with a gone process of this machine; dead workers
elsewhere are failed by their stopped heartbeat.  Every failed trial is then enqueued again
exactly once with its parameters (``retry_of``, :func:`.storage.requeue_failed`), polish
claims of dead workers are released, and parquet files of trials the storage does not call
complete (or pruned) are discarded, so storage and log agree: each complete or pruned trial
has exactly one row.  While a run goes on, a local worker that dies (killed by a signal)
has its trials failed and enqueued again, its claims released, and is replaced; when the
workers end short of the budget (trials whose workers died), the run reaps and goes on.

The parts: :mod:`.storage` opens the study, :mod:`.trial` is the objective optuna calls
(with a pruner, a coarse evaluation first: :mod:`.pruning`), :mod:`.polish` refines the
best designs as the study runs.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import shutil
import signal
import socket
import sys
import time
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._files import write_text_atomic
from ..errors import CdprError, InputError, ResumableError, StudyFileError, WorkerError
from . import log
from .baselines import study_baselines
from .config import StudyConfig, same_study, with_seed
from .lifetime import FolderLock, die_with_parent
from .objective import Sandbox
from .polish import polish_round, polished_waiting, release_claims
from .storage import fail_trial, open_study, requeue_failed, results_id
from .trial import run_trial, trial_objective, worker_name

__all__ = ["run_study", "open_study", "study_status", "format_status", "RunSummary"]


@dataclass
class RunSummary:
    """What a call of :func:`run_study` did and where the study stands."""

    out: str
    storage: str
    completed: int  # complete trials in the study
    ran: int  # trials completed by this call
    best_volume: float
    best_trial: int | None
    baseline_volume: float | None
    interrupted: bool = False

    @property
    def gain(self) -> float | None:
        """Best volume over the best baseline's (None without a feasible baseline)."""
        if not self.baseline_volume:
            return None
        return self.best_volume / self.baseline_volume


def _prepare_folder(config: StudyConfig, out: Path, seed: int) -> None:
    """Create ``out`` with the study file, its ``[optimiser] seed`` the one the first run
    samples with; refuse a folder made by a different study (a resume may take another seed)."""
    import tomli_w

    out.mkdir(parents=True, exist_ok=True)
    stored = out / "study.toml"
    if stored.exists():
        try:
            previous = tomllib.loads(stored.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:  # not TOML, or not UTF-8
            raise StudyFileError(f"{stored}: unreadable ({exc}); use another --out") from None
        if not same_study(previous, config.raw):
            raise StudyFileError(
                f"{out} holds a different study ({stored} differs from {config.path}); "
                "use another --out or the same study file"
            )
    else:
        write_text_atomic(stored, tomli_w.dumps(with_seed(config.raw, seed)))
    spec = config.raw.get("orientations", {"rpy": [[0.0, 0.0, 0.0]]})
    write_text_atomic(out / "orientations.toml", tomli_w.dumps(spec))


def _reap(study, out: Path, journal: bool) -> tuple[int, int]:
    """Fail the RUNNING trials no live process runs, enqueue every failed trial once
    again, release dead workers' polish claims, drop the files of trials that are not
    complete; (failed, re-enqueued).  Called holding the folder's lock, between runs of
    workers: every worker of an earlier run on this folder is dead (module docstring)."""
    from optuna.trial import TrialState

    host, mine = socket.gethostname(), results_id(out)

    def dead(worker: str) -> bool:  # a worker of this machine whose process is gone
        whost, _, pid = (worker or "").rpartition(":")
        return whost == host and pid.isdigit() and not _alive(int(pid))

    failed = 0
    for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        if (
            journal
            or t.user_attrs.get("results_folder") == mine
            or dead(t.user_attrs.get("worker"))
        ):
            failed += fail_trial(study, t)
    requeued = len(requeue_failed(study))  # on trials read after the above
    release_claims(study, lambda worker: journal or dead(worker))
    trials = study.get_trials(deepcopy=False)
    finished = {t.number for t in trials if t.state.is_finished()}
    complete = {t.number for t in trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)}
    for tid in (log.logged_ids(out) & finished) - complete:
        log.discard(out, tid)
    log.discard_partial(out, finished)  # a worker killed while writing a trial's files
    return failed, requeued


def _bury(study, out: Path, worker: str) -> list[int]:
    """A local worker ``worker`` (``host:pid``) died: fail its RUNNING trials, enqueue them
    again, release its polish claims; the trials failed."""
    from optuna.trial import TrialState

    lost = [
        t.number
        for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,))
        if t.user_attrs.get("worker") == worker and fail_trial(study, t)
    ]
    requeue_failed(study, lost)
    release_claims(study, lambda name: name == worker)
    for tid in lost:
        log.discard(out, tid)
    return lost


def _alive(pid: int) -> bool:
    """Whether process ``pid`` of this machine runs (a zombie does not)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rpartition(")")[2].split()[0] != "Z"
    except FileNotFoundError:
        return False
    except OSError:  # no /proc: ask the kernel
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        except PermissionError:
            return True
        return True


def _enqueue_baselines(config: StudyConfig, study) -> None:
    """Enqueue each baseline (fitted to the frame; a derived one for every cable count
    without a usable baseline, :mod:`.baselines`), once; with a variable tilt, once per
    ``baseline_tilts`` angle, labelled "NAME (tilt A°)"."""
    trials = study.get_trials(deepcopy=False)
    have = {t.user_attrs.get("baseline") for t in trials}
    derived_before = {
        t.user_attrs.get("m") for t in trials if t.user_attrs.get("derived_baseline")
    }
    for b in study_baselines(config, derived_before):
        prefix = config.param_prefix(b.m)
        variants = (
            [(b.label, {})]
            if not config.baseline_tilts
            else [(f"{b.label} (tilt {a:g}°)", {"tilt": a}) for a in config.baseline_tilts]
        )
        for label, extra in variants:
            if label in have:
                continue
            study.enqueue_trial(
                {prefix + k: v for k, v in {**b.params, **extra}.items()},
                skip_if_exists=True,
                user_attrs={
                    "baseline": label,
                    "m": b.m,
                    "fit_residual": b.residual,
                    "derived_baseline": b.derived,
                },
            )


# -- running ---------------------------------------------------------------------------
def _counts(study) -> tuple[int, int]:
    """(complete, running) trials of the study."""
    from optuna.trial import TrialState

    states = [
        t.state
        for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.RUNNING))
    ]
    return states.count(TrialState.COMPLETE), states.count(TrialState.RUNNING)


#: A worker stops (exit code 75, the run resumable) after this many trials in a row whose
#: log could not be written (a full disk): each failed and was enqueued again.
UNWRITABLE_TRIALS = 3


def _work(
    config: StudyConfig,
    out: Path,
    storage_url,
    seed: int,
    target: int | None,
    deadline: float | None,
    on_trial=None,
    patient: bool = False,
) -> None:
    """One worker: run trials until the study has ``target`` complete ones or ``deadline`` passes.

    Each trial starts only while complete + running trials stay below ``target``, so K
    workers together run the target (two workers may overshoot it by at most K - 1 when
    they start in the same instant).  Polished designs enqueued before the target was
    met still run (their polish is paid for): the study may end past the target by those.
    A trial whose log cannot be written fails and is enqueued again (:func:`.trial.run_trial`);
    after :data:`UNWRITABLE_TRIALS` of them in a row the worker stops with a
    :class:`~cdpr_design.errors.ResumableError`.
    """
    study = open_study(config, out, storage_url, seed, patient=patient)
    sandbox = Sandbox()
    objective = trial_objective(config, out, sandbox)
    unwritable = 0
    try:
        while True:
            if deadline is not None and time.time() >= deadline:
                return
            if _budget_met(study, target) and not polished_waiting(study):
                return
            trial, state = run_trial(study, objective, out)
            unwritable = unwritable + 1 if state == "FAIL" else 0
            if unwritable >= UNWRITABLE_TRIALS:
                raise ResumableError(
                    f"{unwritable} trials in a row could not write their log in {out} "
                    f"({trial.user_attrs.get('fail_reason', 'see above')}); "
                    "free space and run the same command to resume"
                )
            if on_trial is not None:
                on_trial()
            if config.polish_every and not _budget_met(study, target):
                polish_round(config, study, sandbox, deadline)
    finally:
        sandbox.close(kill=True)


def _budget_met(study, target: int | None) -> bool:
    """Whether complete and running trials reach ``target`` (never without one)."""
    return target is not None and sum(_counts(study)) >= target


#: Exit code of a worker stopped by Ctrl-C (the shell's 128 + SIGINT).
INTERRUPTED = 130
#: Exit code of a worker stopped by a fault outside it (sysexits' EX_TEMPFAIL; its reason printed).
RESUMABLE = 75


def _worker_main(
    study_path: str, out: str, storage_url, seed: int, target, deadline, parent: int, lock
) -> None:
    """Entry point of a worker process (spawned): it dies with its parent ``parent`` and
    holds the run's folder lock (``lock``, the inherited descriptor) while it lives; quiet
    on Ctrl-C and on a fault outside it, which it reports to the parent by its exit code
    (the parent may be between two calls that do not see it)."""
    die_with_parent(parent)
    config = StudyConfig.from_toml(study_path)
    try:
        _work(config, Path(out), storage_url, seed, target, deadline, patient=True)
    except KeyboardInterrupt:
        sys.exit(INTERRUPTED)
    except ResumableError as exc:
        print(f"worker {worker_name()}: stopped: {exc}", file=sys.stderr, flush=True)
        sys.exit(RESUMABLE)


def study_status(study, started: float, ran_from: int, target, deadline) -> dict:
    """Trials done, best volume, trials per minute and time left, for the progress line."""
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    done = len(trials)
    best = max((t.values[0] for t in trials), default=0.0)
    minutes = max((time.time() - started) / 60, 1e-9)
    rate = (done - ran_from) / minutes
    if deadline is not None:
        left = max(deadline - time.time(), 0.0)
    elif target is not None and rate > 0:
        left = max(target - done, 0) / rate * 60
    else:
        left = math.nan
    return {
        "done": done,
        "target": target,
        "best_volume": best,
        "per_minute": rate,
        "seconds_left": left,
    }


def format_status(s: dict) -> str:
    left = s["seconds_left"]
    left_txt = "?" if math.isnan(left) else time.strftime("%H:%M:%S", time.gmtime(left))
    target = f"/{s['target']}" if s["target"] is not None else ""
    return (
        f"trials {s['done']}{target}  best volume {s['best_volume']:.6g} m³  "
        f"{s['per_minute']:.2f} trials/min  left {left_txt}"
    )


def run_study(
    config: StudyConfig,
    out,
    *,
    trials: int | None = None,
    hours: float | None = None,
    storage: str | None = None,
    workers: int = 1,
    seed: int | None = None,
    progress=None,
) -> RunSummary:
    """Run (or resume) the study of ``config`` until it has ``trials`` complete trials or ``hours``
    pass.

    Parameters
    ----------
    config : StudyConfig
    out : path
        The results folder (created; a resume must use the same study file).
    trials, hours : the budget; default the study file's ``optimiser.trials`` / ``hours``.
        ``trials`` counts every complete trial of the study, earlier runs included.
    storage : optuna RDB URL, optional (default: the journal file in ``out``)
    workers : local worker processes
    seed : sampler seed (default the study file's); worker k of a call that finds n trials
        in the study samples with a seed drawn from (seed, k, n), so a resumed run does not
        repeat the random draws of the first one
    progress : callable(status dict), optional, called after trials (see :func:`study_status`)
    """
    if int(workers) != workers or workers < 1:
        raise InputError(f"--workers: expected an integer >= 1, got {workers}")
    if trials is not None and (int(trials) != trials or trials < 1):
        raise InputError(f"--trials: expected an integer >= 1, got {trials}")
    if hours is not None and not (math.isfinite(hours) and hours > 0):
        raise InputError(f"--hours: expected a positive number, got {hours}")
    if trials is None and hours is None:
        trials, hours = config.trials, config.hours
    if seed is not None and (int(seed) != seed or not 0 <= seed < 2**32):
        raise InputError(f"--seed: expected an integer from 0 to 2**32 - 1, got {seed}")
    out = Path(out)
    seed = config.seed if seed is None else int(seed)
    fresh = not out.exists()
    lock = FolderLock(
        out, shared=storage is not None
    ).acquire()  # refused here if another run holds the folder
    try:
        return _run_locked(config, out, lock, trials, hours, storage, workers, seed, progress)
    except CdprError:  # refused (e.g. an unreachable --storage): no folder of it is left behind
        if fresh and not log.logged_ids(out):
            shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        lock.release()


def _run_locked(
    config, out: Path, lock: FolderLock, trials, hours, storage, workers, seed, progress
) -> RunSummary:
    """:func:`run_study` in the folder ``out`` whose lock this process holds."""
    _prepare_folder(config, out, seed)
    study = open_study(config, out, storage, seed)
    failed, requeued = _reap(study, out, journal=storage is None)
    if failed or requeued:
        print(
            f"resuming: {failed} interrupted trial(s) marked failed, {requeued} re-enqueued",
            file=sys.stderr,
        )
    _enqueue_baselines(config, study)
    started = time.time()
    deadline = started + hours * 3600 if hours is not None else None
    ran_from = _counts(study)[0]
    interrupted = False

    def report(*_):
        if progress is not None:
            progress(study_status(study, started, ran_from, trials, deadline))

    try:
        for rounds in range(_ROUNDS):
            n_trials = len(study.get_trials(deepcopy=False))
            if workers == 1:
                _work(
                    config,
                    out,
                    storage,
                    _worker_seed(seed, 0, n_trials),
                    trials,
                    deadline,
                    on_trial=report,
                )
            else:
                _spawn(
                    config,
                    out,
                    storage,
                    study,
                    lock,
                    [_worker_seed(seed, k, n_trials) for k in range(workers)],
                    trials,
                    deadline,
                    report,
                )
            if not _short(study, trials, deadline, journal=storage is None):
                break
            # the workers ended short of the budget: trials of dead workers still RUNNING
            failed, requeued = _reap(study, out, journal=storage is None)
            if failed or requeued:
                print(
                    f"going on: {failed} interrupted trial(s) marked failed, {requeued} "
                    "re-enqueued",
                    file=sys.stderr,
                )
    except KeyboardInterrupt:
        interrupted = True
    return _summary(study, out, storage, ran_from, interrupted)


#: At most this many times do the workers start again after ending short of the budget.
_ROUNDS = 10
#: An RDB storage: how often a run that waits for other machines' trials looks again [s].
_WAIT_SECONDS = 5.0


def _short(study, target, deadline, journal: bool) -> bool:
    """Whether the workers ended before the budget is met: fewer complete trials than the
    target, before the deadline.  On an RDB storage, trials other machines are running count
    as long as they run: this waits for them to end (or to be failed for a stopped heartbeat,
    and retried: then the budget is short)."""
    import optuna

    while target is not None and (deadline is None or time.time() < deadline):
        complete, running = _counts(study)
        if complete >= target:
            return False
        if journal or complete + running < target or polished_waiting(study):
            return True
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            optuna.storages.fail_stale_trials(study)
        if _counts(study)[1] == running:
            time.sleep(_WAIT_SECONDS)
    return False


def _worker_seed(seed: int, k: int, n_trials: int) -> int:
    return int(np.random.SeedSequence([seed, k, n_trials]).generate_state(1)[0])


#: A run replaces workers killed by a signal (the kernel's out-of-memory killer, kill -9)
#: at most this many times per worker it started.
REPLACEMENTS = 3


def _spawn(
    config, out: Path, storage, study, lock: FolderLock, seeds, target, deadline, report
) -> None:
    """Run the workers (one process per seed, spawned) until they end.  A worker killed by
    a signal has its trials failed and enqueued again and its polish claims released
    (:func:`_bury`), and is replaced; one that stops on an outside fault (exit code 75)
    is not.  Raises KeyboardInterrupt when a worker was interrupted,
    :class:`~cdpr_design.errors.ResumableError` when one stopped on a fault,
    :class:`~cdpr_design.errors.WorkerError` when one failed."""
    ctx = mp.get_context("spawn")
    stored = str(out / "study.toml")
    parent = os.getpid()

    def start(k: int, seed: int):
        p = ctx.Process(
            target=_worker_main,
            name=f"cdpr-design worker {k}",
            args=(stored, str(out), storage, seed, target, deadline, parent, lock.for_child()),
        )
        p.start()
        return p

    procs = {k: start(k, seed) for k, seed in enumerate(seeds)}
    ended, replaced = [], 0
    try:
        while procs:
            for k, p in list(procs.items()):
                p.join(timeout=2.0 / len(procs))
                if p.exitcode is None:
                    continue
                del procs[k]
                ended.append(p.exitcode)
                if p.exitcode >= 0:
                    continue
                name = f"{socket.gethostname()}:{p.pid}"
                lost = _bury(study, out, name)
                what = f"worker {k} (pid {p.pid}) was killed by {signal.Signals(-p.exitcode).name}"
                if lost:
                    what += (
                        f"; trial(s) {', '.join(map(str, lost))} marked failed and enqueued again"
                    )
                if replaced < REPLACEMENTS * len(seeds) and (
                    not _budget_met(study, target) or polished_waiting(study)
                ):
                    replaced += 1
                    ended.pop()
                    procs[k] = start(
                        k,
                        _worker_seed(
                            seeds[k], 1000 + replaced, len(study.get_trials(deepcopy=False))
                        ),
                    )
                    what += "; a new worker takes its place"
                print(what, file=sys.stderr, flush=True)
            report()
    except KeyboardInterrupt:
        for p in procs.values():
            p.join(timeout=30)
        raise
    finally:
        for p in procs.values():
            if p.is_alive():
                p.terminate()
                p.join()
    if INTERRUPTED in ended:
        raise KeyboardInterrupt
    if RESUMABLE in ended:
        raise ResumableError(
            f"{ended.count(RESUMABLE)} worker(s) stopped (their reason above); "
            "run the same command to resume"
        )
    bad = [code for code in ended if code not in (0, RESUMABLE)]
    if bad:
        raise WorkerError(
            f"{len(bad)} worker(s) ended with exit codes {bad} (their messages above); "
            "run the same command to resume"
        )


def _summary(study, out: Path, storage, ran_from: int, interrupted: bool) -> RunSummary:
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    best = max(trials, key=lambda t: t.values[0], default=None)
    base = [t.values[0] for t in trials if t.user_attrs.get("baseline")]
    return RunSummary(
        out=str(out),
        storage=storage or str(out / "study.journal"),
        completed=len(trials),
        ran=len(trials) - ran_from,
        best_volume=best.values[0] if best else 0.0,
        best_trial=best.number if best else None,
        baseline_volume=max(base) if base else None,
        interrupted=interrupted,
    )
