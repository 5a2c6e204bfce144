"""Running a design study with optuna: storage, samplers, workers, resume, progress.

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
storage and log agree: each complete or pruned trial has exactly one row.  With a pruner
(:mod:`.pruning`) each trial is first evaluated coarsely; a pruned trial's row holds
those coarse figures.
"""

from __future__ import annotations

import json
import math
import os
import socket
import sys
import time
import tomllib
import warnings
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

from .._files import write_text_atomic
from ..errors import InputError, StudyFileError
from ..io import load_robot
from . import log
from .config import StudyConfig, same_study, with_seed
from .objective import Sandbox, evaluate_design
from .space import fit_to_boxes

__all__ = ["run_study", "open_study", "study_status", "format_status", "RunSummary"]

HEARTBEAT_SECONDS = 20  # RDB storages: a trial without a heartbeat for 3x this is failed
STORAGE_ATTEMPTS = 3  # opening a new RDB storage (its tables are created by the first worker)


def _worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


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


# -- storage and study -------------------------------------------------------------------
def _storage(url: str | None, out: Path):
    import optuna

    if url is None:
        from optuna.storages.journal import JournalFileBackend, JournalFileOpenLock

        path = out / "study.journal"
        _repair_journal(path)
        return optuna.storages.JournalStorage(JournalFileBackend(str(path), lock_obj=JournalFileOpenLock(str(path))))
    if not url.startswith(("postgresql", "mysql", "sqlite")):
        raise InputError(f"--storage: expected an RDB URL (postgresql://..., mysql://..., sqlite:///...), got {url!r}")
    import warnings

    from sqlalchemy.exc import IntegrityError

    for attempt in range(STORAGE_ATTEMPTS):
        try:
            with warnings.catch_warnings():  # heartbeats are "experimental" in optuna, and we rely on them
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                return optuna.storages.RDBStorage(url, heartbeat_interval=HEARTBEAT_SECONDS,
                                                  grace_period=3 * HEARTBEAT_SECONDS,
                                                  heartbeat_stale_trial_callback=_retry_failed)
        except Exception as exc:  # sqlalchemy raises many types for a bad URL or a refused connection
            if isinstance(exc, IntegrityError) and attempt + 1 < STORAGE_ATTEMPTS:
                time.sleep(1.0 + attempt)  # workers creating a new database's tables at the same instant
                continue
            raise InputError(f"--storage {url}: cannot open the storage ({type(exc).__name__}: "
                             f"{str(exc).splitlines()[0] if str(exc) else ''})") from None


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
    print(f"warning: {path}: removed an unfinished last record ({len(data) - cut} bytes)", file=sys.stderr)


def _sampler(config: StudyConfig, seed: int):
    import optuna

    if config.sampler == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if config.sampler == "cmaes":  # pruned trials are most of a pruned study: CMA-ES
        # ignores them by default and, with fewer complete trials than its population,
        # never leaves its first distribution (an 8-minute overnight study completed 1
        # sampled design of ~2,800); the option's "experimental" warning is silenced
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False,
                                                consider_pruned_trials=True)
    if config.sampler == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed)
    # multivariate TPE (one joint density over the parameters) with the constant liar, so
    # parallel workers do not sample next to each other's running trials
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=10, multivariate=True, constant_liar=True)


def open_study(config: StudyConfig, out: Path, storage_url: str | None, seed: int | None = None):
    """The optuna study of ``config`` in ``storage_url`` (default: the journal file in ``out``)."""
    import optuna

    from .pruning import make_pruner

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna.create_study(study_name=config.name, storage=_storage(storage_url, out),
                               sampler=_sampler(config, config.seed if seed is None else seed),
                               pruner=make_pruner(config), directions=config.directions, load_if_exists=True)


def _retry_failed(study, trial) -> None:
    """Enqueue a failed trial's parameters again, once (marked ``retry_of``)."""
    attrs = {k: v for k, v in trial.user_attrs.items() if k in ("m", "baseline", "fit_residual", "refined_from")}
    study.enqueue_trial(trial.params, user_attrs={**attrs, "retry_of": trial.number})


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
            _retry_failed(study, t)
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
    """Enqueue each baseline (fitted to the frame), once; with a variable tilt, once per
    ``baseline_tilts`` angle, labelled "NAME (tilt A°)"."""
    have = {t.user_attrs.get("baseline") for t in study.get_trials(deepcopy=False)}
    for spec in config.baselines:
        robot = load_robot(spec)
        design = config.designs[robot.m]
        fitted = fit_to_boxes(robot, design.frame, design.platform)
        params, residual = design.project(fitted)
        prefix = config.param_prefix(robot.m)
        variants = [(robot.name, {})] if not config.baseline_tilts else \
            [(f"{robot.name} (tilt {a:g}°)", {"tilt": a}) for a in config.baseline_tilts]
        for label, extra in variants:
            if label in have:
                continue
            study.enqueue_trial({prefix + k: v for k, v in {**params, **extra}.items()}, skip_if_exists=True,
                                user_attrs={"baseline": label, "m": robot.m, "fit_residual": residual})


# -- the objective ---------------------------------------------------------------------
def _objective(config: StudyConfig, out: Path, sandbox: Sandbox):
    import optuna

    def objective(trial):
        t0 = time.perf_counter()
        trial.set_user_attr("worker", _worker_name())
        m = trial.user_attrs.get("m")
        design = config.design_for_trial(trial.number, m)
        trial.set_user_attr("m", design.m)
        prefix = config.param_prefix(design.m)
        params = {}
        for p in design.parameters:
            if p.choices:
                params[p.name] = trial.suggest_categorical(prefix + p.name, list(p.choices))
            else:
                params[p.name] = trial.suggest_float(prefix + p.name, p.low, p.high)
        name = f"{config.name} trial {trial.number}"

        def write(outcome, state):
            row = outcome.row
            row.update(trial_id=trial.number, state=state, values=outcome.values, params_json=json.dumps(trial.params),
                       baseline=trial.user_attrs.get("baseline"), fit_residual=trial.user_attrs.get("fit_residual"),
                       refined_from=trial.user_attrs.get("refined_from"),
                       seconds_trial=time.perf_counter() - t0, started=trial.datetime_start,
                       finished=datetime.now(timezone.utc), worker=_worker_name())
            log.write_trial(out, row, outcome.slices)
            return row

        if config.pruner != "none" and not trial.user_attrs.get("baseline") and "refined_from" not in trial.user_attrs:
            coarse = _coarse(config, design, params, name, sandbox, trial)
            if coarse is not None:
                write(coarse, "PRUNED")
                raise optuna.TrialPruned(coarse.row["reason"])
        outcome = evaluate_design(config, design, params, name=name, sandbox=sandbox)
        row = write(outcome, "COMPLETE")
        for key in ("volume", "feasible", "reason", "frame_volume"):
            trial.set_user_attr(key, row[key])
        return outcome.values[0] if len(outcome.values) == 1 else tuple(outcome.values)

    return objective


def _coarse(config: StudyConfig, design, params: dict, name: str, sandbox: Sandbox, trial):
    """The first, coarse evaluation of a trial (:mod:`.pruning`): reported to optuna, and
    its outcome, marked as pruned, when the pruner stops the trial (else None).  For an
    orientation set, the set's own coarse volume: the tight bound (on 71 sampled overnight
    designs its optimistic reading at tol 3e-2 was a median 1.09x their volume, at least
    1.05x; their first orientation's volume, which holds the set's WCW, 2.55x at 1e-2)."""
    from dataclasses import replace

    from .pruning import kth_best, optimistic

    coarse_config = replace(config, tol=config.prune_tol, margin_samples=0, log_slices="none")
    coarse = evaluate_design(coarse_config, design, params, name=name, sandbox=sandbox)
    volume, error = float(coarse.row["volume"]), float(coarse.row["volume_error"])
    trial.set_user_attr("coarse_volume", volume)
    trial.set_user_attr("coarse_error", error)
    # the bound rule needs a bound of the score: the WCW volume holds every limited volume
    # (a WFW objective is refused with it); the median rule compares the coarse scores
    reported = volume if config.pruner == "bound" else float(coarse.values[0])
    trial.report(reported, step=0)
    if not trial.should_prune():
        return None
    why = coarse.row["reason"]
    what = "the orientation set's coarse volume" if len(coarse.row["orientation_volumes"]) > 1 else "coarse volume"
    if config.pruner == "bound":
        rule = (f"{optimistic(volume, error, config.prune_tol):.6g} m³ at most ({what} {volume:.6g} ± "
                f"{error:.2g} m³ at tol {config.prune_tol:g}) < {kth_best(trial.study, config.prune_top, design.m):.6g} m³, "
                f"the {_ordinal(config.prune_top)}best score" + (f" of {design.m} cables" if len(config.designs) > 1 else ""))
    else:
        what = f"coarse score ({config.objective_volume} volume)"
        rule = f"{what} {reported:.6g} m³ at tol {config.prune_tol:g} below the median of the earlier trials"
    coarse.row.update(feasible=False, objective=0.0, reason=f"pruned: {rule}" + (f" ({why})" if why else ""))
    coarse.values = [0.0] * len(coarse.values)
    return coarse


def _ordinal(k: int) -> str:
    """What precedes "best score" for the k-th: nothing for 1, else "2nd ", "3rd ", "4th "..."""
    if k == 1:
        return ""
    suffix = "th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix} "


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
    objective = _objective(config, out, sandbox)
    callbacks = [on_trial] if on_trial else None
    try:
        while True:
            if deadline is not None and time.time() >= deadline:
                return
            if _budget_met(study, target) and not _polished_waiting(study):
                return
            study.optimize(objective, n_trials=1, callbacks=callbacks)
            if config.polish_every and not _budget_met(study, target):
                _polish(config, study, sandbox, deadline)
    finally:
        sandbox.close(kill=True)


def _budget_met(study, target: int | None) -> bool:
    """Whether complete and running trials reach ``target`` (never without one)."""
    return target is not None and sum(_counts(study)) >= target


def _polished_waiting(study) -> bool:
    """Whether a polished design waits in the queue (enqueued, not yet asked for)."""
    from optuna.trial import TrialState

    return any("refined_from" in t.user_attrs for t in study.get_trials(deepcopy=False, states=(TrialState.WAITING,)))


#: Study attribute POLISH_OF + N, the worker's name: trial N's polish is claimed by that worker
#: (from its start, so that no round polishes N again while it runs, nor after it: a polish
#: that gains nothing enqueues nothing, and the same start would give the same result).
#: None: released (the polish stopped at the study's deadline).
POLISH_OF = "polish_of_"


def _polish_due(config: StudyConfig, study) -> list:
    """The trials to polish now: after every ``polish_every`` sampled (not polished)
    trials, complete or pruned, the ``polish_top`` best feasible complete ones whose
    polish no worker has claimed (:data:`POLISH_OF`), sampled designs before polished
    ones (which are polished again only when no sampled design is left); they are
    claimed here.  (Pruned trials count: under the bound pruner nearly every sampled
    design is pruned, and a count of complete ones alone held the overnight study's
    first polish past 15 minutes.)

    Each round is claimed by one worker (a study attribute ``polish_round_N`` naming it,
    read back after writing: two workers that write in the same instant may both polish,
    which costs time, not correctness).  A polish outlasts the round: the other worker
    may reach the next one meanwhile, and then polishes the next best design instead."""
    from optuna.trial import TrialState

    trials = study.get_trials(deepcopy=False)
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    sampled = [t for t in trials if t.state in (TrialState.COMPLETE, TrialState.PRUNED)
               and t.user_attrs.get("refined_from") is None]
    rounds = len(sampled) // config.polish_every
    key = f"polish_round_{rounds}"
    if rounds == 0 or key in study.user_attrs:
        return []
    study.set_user_attr(key, _worker_name())
    if study.user_attrs.get(key) != _worker_name():
        return []
    claimed = {int(k[len(POLISH_OF):]) for k, v in study.user_attrs.items() if k.startswith(POLISH_OF) and v}
    claimed |= {t.user_attrs.get("refined_from") for t in trials}  # polished by `refine` or before the claims
    # sampled designs first: a polished one polished again climbs little (the 1-hour
    # overnight run's chain 71.93 -> 72.35 m³), a sampled one much (51.57 -> 79.71 m³)
    best = sorted((t for t in complete if t.user_attrs.get("feasible") and t.number not in claimed),
                  key=lambda t: (t.user_attrs.get("refined_from") is not None, -t.values[0], t.number))[:config.polish_top]
    for t in best:
        study.set_user_attr(f"{POLISH_OF}{t.number}", _worker_name())
    return best


def _polish(config: StudyConfig, study, sandbox: Sandbox, deadline: float | None) -> None:
    """Polish the trials that are due (:func:`_polish_due`) with the exact volume gradient
    (:func:`~cdpr_design.design.refine.refine_params`, in the sandbox: at most 3 evaluations
    per iteration, each under ``max_seconds``, and stopped at the study's ``deadline``
    [epoch s]) and enqueue each result as a trial with
    ``refined_from``; the next trials asked for, by any worker, run them.  A polish that
    sees nothing better than its start enqueues nothing, and that trial is not polished again."""
    from functools import partial

    from .refine import refine_params

    for t in _polish_due(config, study):
        left = None if deadline is None else deadline - time.time()
        if left is not None and left <= 0:
            return
        m = int(t.user_attrs["m"])
        design, prefix = config.designs[m], config.param_prefix(m)
        params = {k[len(prefix):]: v for k, v in t.params.items()}
        limit = None if config.max_seconds is None else 3 * config.polish_iterations * config.max_seconds
        by_deadline = left is not None and (limit is None or left < limit)  # the study's end comes first
        try:
            new, _, _ = sandbox.run(partial(refine_params, iterations=config.polish_iterations),
                                    (config, design, params), left if by_deadline else limit)
        except Exception as exc:  # noqa: BLE001 - a polish that fails leaves the study as it was
            if by_deadline and isinstance(exc, TimeoutError):
                print(f"polish of trial {t.number} stopped at the study's deadline", file=sys.stderr)
                study.set_user_attr(f"{POLISH_OF}{t.number}", None)  # released: a resumed study polishes it
                return
            print(f"polish of trial {t.number} skipped: {type(exc).__name__}: {exc}", file=sys.stderr)
            continue
        if new == params:  # no better design seen: nothing to run (and the claim stays)
            continue
        study.enqueue_trial({prefix + k: v for k, v in new.items()}, user_attrs={"m": m, "refined_from": t.number})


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
    import numpy as np

    return int(np.random.SeedSequence([seed, k, n_trials]).generate_state(1)[0])


def _spawn(config, out, storage, seeds, target, deadline, report) -> None:
    import multiprocessing as mp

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
