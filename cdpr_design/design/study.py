"""Running a design study with optuna: workers, budget, resume, progress.

The study's results folder (``results/NAME`` by default) holds::

    study.toml          the study file the folder was made with (a resume must match it)
    orientations.toml   the orientation set, for ``cdpr-design volume --orientations``
    study.journal       the embedded optuna storage (a journal file; no server needed)
    trials/, slices/    the parquet trial log (see :mod:`cdpr_design.design.log`)

``--storage postgresql://...`` (any optuna RDB URL) shares one study between workers on
many machines; ``workers=K`` runs K local processes.  Resume: the same call continues the
study.  Trials left RUNNING by a dead worker of this machine (its pid is gone) are marked
failed at start; with an RDB storage, dead workers elsewhere are caught by optuna's
heartbeat.  Every failed trial is re-enqueued once with its parameters (``retry_of``), and
parquet files of trials the storage does not call complete (or pruned) are discarded, so
storage and log agree: each complete or pruned trial has exactly one row.

The parts: :mod:`.storage` opens the study, :mod:`.trial` is the objective optuna calls
(with a pruner, a coarse evaluation first: :mod:`.pruning`), :mod:`.polish` refines the
best designs as the study runs.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import socket
import sys
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._files import write_text_atomic
from ..errors import InputError, StudyFileError
from ..io import load_robot
from . import log
from .baselines import study_baselines
from .config import StudyConfig, same_study, with_seed
from .objective import Sandbox
from .polish import polish_round, polished_waiting
from .space import fit_to_boxes
from .storage import open_study, retry_failed
from .trial import trial_objective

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
        except (OSError, tomllib.TOMLDecodeError) as exc:
            raise StudyFileError(f"{stored}: unreadable ({exc}); use another --out") from None
        if not same_study(previous, config.raw):
            raise StudyFileError(f"{out} holds a different study ({stored} differs from {config.path}); "
                                 "use another --out or the same study file")
    else:
        write_text_atomic(stored, tomli_w.dumps(with_seed(config.raw, seed)))
    spec = config.raw.get("orientations", {"rpy": [[0.0, 0.0, 0.0]]})
    write_text_atomic(out / "orientations.toml", tomli_w.dumps(spec))


def _reap(study, out: Path) -> tuple[int, int]:
    """Fail this machine's dead RUNNING trials, re-enqueue failed ones, drop their parquet files."""
    from optuna.trial import TrialState

    host = socket.gethostname()
    failed = 0
    for t in study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
        worker = t.user_attrs.get("worker", "")
        whost, _, pid = worker.rpartition(":")
        if whost == host and pid.isdigit() and not _alive(int(pid)):
            study._storage.set_trial_state_values(t._trial_id, TrialState.FAIL)
            failed += 1
    trials = study.get_trials(deepcopy=False)
    retried = {t.user_attrs["retry_of"] for t in trials if "retry_of" in t.user_attrs}
    requeued = 0
    for t in trials:
        if t.state == TrialState.FAIL and t.number not in retried:
            retry_failed(study, t)
            requeued += 1
    finished = {t.number for t in study.get_trials(deepcopy=False) if t.state.is_finished()}
    complete = {t.number for t in trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)}
    for tid in (log.logged_ids(out) & finished) - complete:
        log.discard(out, tid)
    log.discard_partial(out, finished)  # a worker killed while writing a trial's files
    return failed, requeued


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
    derived_before = {t.user_attrs.get("m") for t in trials if t.user_attrs.get("derived_baseline")}
    for b in study_baselines(config, derived_before):
        prefix = config.param_prefix(b.m)
        variants = [(b.label, {})] if not config.baseline_tilts else \
            [(f"{b.label} (tilt {a:g}°)", {"tilt": a}) for a in config.baseline_tilts]
        for label, extra in variants:
            if label in have:
                continue
            study.enqueue_trial({prefix + k: v for k, v in {**b.params, **extra}.items()}, skip_if_exists=True,
                                user_attrs={"baseline": label, "m": b.m, "fit_residual": b.residual,
                                            "derived_baseline": b.derived})


# -- running ---------------------------------------------------------------------------
def _counts(study) -> tuple[int, int]:
    """(complete, running) trials of the study."""
    from optuna.trial import TrialState

    states = [t.state for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.RUNNING))]
    return states.count(TrialState.COMPLETE), states.count(TrialState.RUNNING)


def _work(config: StudyConfig, out: Path, storage_url, seed: int, target: int | None, deadline: float | None,
          on_trial=None) -> None:
    """One worker: run trials until the study has ``target`` complete ones or ``deadline`` passes.

    Each trial starts only while complete + running trials stay below ``target``, so K
    workers together run the target (two workers may overshoot it by at most K - 1 when
    they start in the same instant).  Polished designs enqueued before the target was
    met still run (their polish is paid for): the study may end past the target by those.
    """
    study = open_study(config, out, storage_url, seed)
    sandbox = Sandbox()
    objective = trial_objective(config, out, sandbox)
    callbacks = [on_trial] if on_trial else None
    try:
        while True:
            if deadline is not None and time.time() >= deadline:
                return
            if _budget_met(study, target) and not polished_waiting(study):
                return
            study.optimize(objective, n_trials=1, callbacks=callbacks)
            if config.polish_every and not _budget_met(study, target):
                polish_round(config, study, sandbox, deadline)
    finally:
        sandbox.close(kill=True)


def _budget_met(study, target: int | None) -> bool:
    """Whether complete and running trials reach ``target`` (never without one)."""
    return target is not None and sum(_counts(study)) >= target


#: Exit code of a worker stopped by Ctrl-C (the shell's 128 + SIGINT).
INTERRUPTED = 130


def _worker_main(study_path: str, out: str, storage_url, seed: int, target, deadline) -> None:
    """Entry point of a worker process (spawned): quiet on Ctrl-C, which it reports to the
    parent by its exit code (the parent may be between two calls that do not see it)."""
    config = StudyConfig.from_toml(study_path)
    try:
        _work(config, Path(out), storage_url, seed, target, deadline)
    except KeyboardInterrupt:
        sys.exit(INTERRUPTED)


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
    return {"done": done, "target": target, "best_volume": best, "per_minute": rate, "seconds_left": left}


def format_status(s: dict) -> str:
    left = s["seconds_left"]
    left_txt = "?" if math.isnan(left) else time.strftime("%H:%M:%S", time.gmtime(left))
    target = f"/{s['target']}" if s["target"] is not None else ""
    return (f"trials {s['done']}{target}  best volume {s['best_volume']:.6g} m³  "
            f"{s['per_minute']:.2f} trials/min  left {left_txt}")


def run_study(config: StudyConfig, out, *, trials: int | None = None, hours: float | None = None,
              storage: str | None = None, workers: int = 1, seed: int | None = None, progress=None) -> RunSummary:
    """Run (or resume) the study of ``config`` until it has ``trials`` complete trials or ``hours`` pass.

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
    _prepare_folder(config, out, seed)
    study = open_study(config, out, storage, seed)
    failed, requeued = _reap(study, out)
    if failed or requeued:
        print(f"resuming: {failed} interrupted trial(s) marked failed, {requeued} re-enqueued", file=sys.stderr)
    _enqueue_baselines(config, study)
    started = time.time()
    deadline = started + hours * 3600 if hours is not None else None
    ran_from = _counts(study)[0]
    n_trials = len(study.get_trials(deepcopy=False))
    interrupted = False

    def report(*_):
        if progress is not None:
            progress(study_status(study, started, ran_from, trials, deadline))

    try:
        if workers == 1:
            _work(config, out, storage, _worker_seed(seed, 0, n_trials), trials, deadline, on_trial=report)
        else:
            _spawn(config, out, storage, [_worker_seed(seed, k, n_trials) for k in range(workers)], trials, deadline,
                   report)
    except KeyboardInterrupt:
        interrupted = True
    return _summary(study, out, storage, ran_from, interrupted)


def _worker_seed(seed: int, k: int, n_trials: int) -> int:
    return int(np.random.SeedSequence([seed, k, n_trials]).generate_state(1)[0])


def _spawn(config, out, storage, seeds, target, deadline, report) -> None:
    ctx = mp.get_context("spawn")
    stored = str(out / "study.toml")
    procs = [ctx.Process(target=_worker_main, args=(stored, str(out), storage, seed, target, deadline),
                         name=f"cdpr-design worker {k}") for k, seed in enumerate(seeds)]
    for p in procs:
        p.start()
    try:
        while any(p.is_alive() for p in procs):
            for p in procs:
                p.join(timeout=2.0 / len(procs))
            report()
    except KeyboardInterrupt:
        for p in procs:
            p.join(timeout=30)
        raise
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
                p.join()
    if any(p.exitcode == INTERRUPTED for p in procs):
        raise KeyboardInterrupt
    bad = [p.exitcode for p in procs if p.exitcode not in (0, None)]
    if bad:
        raise RuntimeError(f"{len(bad)} worker(s) exited with codes {bad}")


def _summary(study, out: Path, storage, ran_from: int, interrupted: bool) -> RunSummary:
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    best = max(trials, key=lambda t: t.values[0], default=None)
    base = [t.values[0] for t in trials if t.user_attrs.get("baseline")]
    return RunSummary(out=str(out), storage=storage or str(out / "study.journal"), completed=len(trials),
                      ran=len(trials) - ran_from, best_volume=best.values[0] if best else 0.0,
                      best_trial=best.number if best else None, baseline_volume=max(base) if base else None,
                      interrupted=interrupted)
