"""Where a study lives: its optuna storage, opened with the study's sampler and pruner.

The default storage is a journal file in the results folder (``study.journal``; no
server needed); ``--storage postgresql://...`` (any optuna RDB URL) shares one study
between workers on many machines.  With an RDB storage, a trial whose worker stopped
sending heartbeats is failed by optuna and enqueued again once (:func:`retry_failed`).
optuna is imported only when a storage is opened.
"""

from __future__ import annotations

import sys
import time
import warnings
from pathlib import Path

from ..errors import InputError
from .config import StudyConfig

__all__ = ["open_study", "storage", "sampler", "retry_failed", "HEARTBEAT_SECONDS", "STORAGE_ATTEMPTS"]

HEARTBEAT_SECONDS = 20  # RDB storages: a trial without a heartbeat for 3x this is failed
STORAGE_ATTEMPTS = 3  # opening a new RDB storage (its tables are created by the first worker)


def storage(url: str | None, out: Path):
    """The optuna storage at the RDB ``url``, or the journal file in ``out`` (None)."""
    import optuna

    if url is None:
        from optuna.storages.journal import JournalFileBackend, JournalFileOpenLock

        path = out / "study.journal"
        _repair_journal(path)
        return optuna.storages.JournalStorage(JournalFileBackend(str(path), lock_obj=JournalFileOpenLock(str(path))))
    if not url.startswith(("postgresql", "mysql", "sqlite")):
        raise InputError(f"--storage: expected an RDB URL (postgresql://..., mysql://..., sqlite:///...), got {url!r}")
    from sqlalchemy.exc import IntegrityError

    for attempt in range(STORAGE_ATTEMPTS):
        try:
            with warnings.catch_warnings():  # heartbeats are "experimental" in optuna, and we rely on them
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                return optuna.storages.RDBStorage(url, heartbeat_interval=HEARTBEAT_SECONDS,
                                                  grace_period=3 * HEARTBEAT_SECONDS,
                                                  heartbeat_stale_trial_callback=retry_failed)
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

    from .pruning import make_pruner  # imports optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna.create_study(study_name=config.name, storage=storage(storage_url, out),
                               sampler=sampler(config, config.seed if seed is None else seed),
                               pruner=make_pruner(config), directions=config.directions, load_if_exists=True)


def retry_failed(study, trial) -> None:
    """Enqueue a failed trial's parameters again, once (marked ``retry_of``)."""
    attrs = {k: v for k, v in trial.user_attrs.items() if k in ("m", "baseline", "fit_residual", "refined_from", "derived_baseline")}
    study.enqueue_trial(trial.params, user_attrs={**attrs, "retry_of": trial.number})
