"""One trial of a study: the objective, and the step that asks for a trial, runs it and tells.

:func:`trial_objective` makes the objective for a study and its results folder.  A trial
suggests the design's parameters (with the prefix of its cable count; under successive
halving its count and tolerance are its rung's, :mod:`.halving`), evaluates the design
(:func:`.objective.evaluate_design`, in the sandbox) and writes its row and slices to the
trial log (:mod:`.log`).  Under a pruner a sampled trial is first evaluated coarsely
(:mod:`.pruning`); a trial the pruner stops is logged with those coarse figures.

:func:`run_trial` is optuna's ask-run-tell step, with the faults of a long run handled in
it: a trial whose log cannot be written (disk full: :class:`TrialLogError`) is failed with
its reason (user attribute ``fail_reason``) and enqueued again, and the study goes on; a
trial failed meanwhile by another worker (its heartbeat stopped during a storage outage) is
left to its retry.  optuna is imported only when a trial runs.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import socket
import sys
import threading
import time
from dataclasses import replace
from datetime import datetime, timezone
from pathlib import Path

from . import log
from .config import StudyConfig
from .halving import trial_rung
from .objective import Sandbox, evaluate_design

__all__ = ["trial_objective", "worker_name", "run_trial", "TrialLogError"]


#: The errors of a file system that cannot take more writes (full, over quota, read-only, failing).
_UNWRITABLE = (errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EIO)


class TrialLogError(OSError):
    """A trial's row or slices could not be written (the disk is full, the folder is gone)."""


def worker_name() -> str:
    """This process as the studies name their workers: ``host:pid``."""
    return f"{socket.gethostname()}:{os.getpid()}"


def trial_objective(config: StudyConfig, out: Path, sandbox: Sandbox):
    """The objective optuna calls for each trial of ``config``'s study, logging into ``out``.

    Parameters
    ----------
    config : StudyConfig
    out : Path
        The study's results folder (its trial log is written there).
    sandbox : Sandbox
        Where the designs are evaluated (under ``config.max_seconds``).

    Returns
    -------
    callable
        ``objective(trial)``: the trial's objective values (the volume first); raises
        :class:`optuna.TrialPruned` when the pruner stops the trial.
    """
    import optuna

    def objective(trial):
        t0 = time.perf_counter()
        if (
            trial.user_attrs.get("worker") != worker_name()
        ):  # the study's storages name it at creation
            trial.set_user_attr("worker", worker_name())
        m = trial.user_attrs.get("m")
        evaluated, rung = config, None
        if config.allocation == "halving":  # may wait for an earlier rung's trials
            rung = trial_rung(config, trial.study, trial.number)
            m = rung.count_of(trial.number) if m is None else m
            evaluated = replace(config, tol=rung.tol)
            trial.set_user_attr("rung", rung.index)
            trial.set_user_attr("rung_tol", rung.tol)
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
            row.update(
                trial_id=trial.number,
                state=state,
                values=outcome.values,
                params_json=json.dumps(trial.params),
                baseline=trial.user_attrs.get("baseline"),
                fit_residual=trial.user_attrs.get("fit_residual"),
                refined_from=trial.user_attrs.get("refined_from"),
                seconds_trial=time.perf_counter() - t0,
                started=trial.datetime_start,
                finished=datetime.now(timezone.utc),
                worker=worker_name(),
                rung=None if rung is None else rung.index,
                tol=evaluated.tol,
            )
            try:
                log.write_trial(out, row, outcome.slices)
            except OSError as exc:  # written atomically: nothing of it is left behind
                raise TrialLogError(
                    exc.errno, f"cannot write its log in {out}: {exc.strerror or exc}"
                ) from None
            return row

        if (
            config.pruner != "none"
            and not trial.user_attrs.get("baseline")
            and "refined_from" not in trial.user_attrs
        ):
            coarse = _coarse(evaluated, design, params, name, sandbox, trial)
            if coarse is not None:
                write(coarse, "PRUNED")
                raise optuna.TrialPruned(coarse.row["reason"])
        outcome = evaluate_design(evaluated, design, params, name=name, sandbox=sandbox)
        row = write(outcome, "COMPLETE")
        for key in ("volume", "feasible", "reason", "frame_volume"):
            trial.set_user_attr(key, row[key])
        return outcome.values[0] if len(outcome.values) == 1 else tuple(outcome.values)

    return objective


def _coarse(config: StudyConfig, design, params: dict, name: str, sandbox: Sandbox, trial):
    """The first, coarse evaluation of a trial (:mod:`.pruning`): reported to optuna, and
    its outcome, marked as pruned, when the pruner stops the trial (else None).  For an
    orientation set, the set's own coarse volume: the tight bound (the first orientation's
    volume also bounds the set's, since the set's WCW lies in it, but far more loosely;
    ``benchmarks/prune_bounds.py`` compares the two)."""
    from .pruning import kth_best, optimistic  # imports optuna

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
    what = (
        "the orientation set's coarse volume"
        if len(coarse.row["orientation_volumes"]) > 1
        else "coarse volume"
    )
    if config.pruner == "bound":
        rule = (
            f"{optimistic(volume, error, config.prune_tol):.6g} m³ at most ({what} {volume:.6g} ± "
            f"{error:.2g} m³ at tol {config.prune_tol:g}) < "
            f"{kth_best(trial.study, config.prune_top, design.m):.6g} m³, the "
            f"{_ordinal(config.prune_top)}best score"
            + (f" of {design.m} cables" if len(config.designs) > 1 else "")
        )
    else:
        what = f"coarse score ({config.objective_volume} volume)"
        rule = (
            f"{what} {reported:.6g} m³ at tol {config.prune_tol:g} below the median of the "
            "earlier trials"
        )
    coarse.row.update(
        feasible=False, objective=0.0, reason=f"pruned: {rule}" + (f" ({why})" if why else "")
    )
    coarse.values = [0.0] * len(coarse.values)
    return coarse


def _ordinal(k: int) -> str:
    """What precedes "best score" for the k-th: nothing for 1, else "2nd ", "3rd ", "4th "..."""
    if k == 1:
        return ""
    suffix = "th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix} "


def run_trial(study, objective, out: Path) -> tuple[object, str]:
    """Ask for a trial, run ``objective`` on it and tell its state: (the trial, its state's
    name).

    - A :class:`TrialLogError` fails the trial with its reason (``fail_reason``), removes
      what of its log was written (its slices) and enqueues it again: state "FAIL", the
      study goes on.
    - A trial finished meanwhile by another process (failed as stale while the storage was
      unreachable) is left to its retry: state "LOST", its files discarded.
    - The storage itself unwritable (the journal on a full disk) raises
      :class:`~cdpr_design.errors.ResumableError`; the trial stays RUNNING, and the resume
      fails and retries it.
    - Ctrl-C, or an error of the objective (a bug), fails the trial and propagates.
    """
    import warnings

    import optuna
    from optuna.trial import TrialState

    from ..errors import ResumableError
    from .storage import requeue_failed

    try:
        if getattr(study._storage, "get_heartbeat_interval", lambda: None)():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                optuna.storages.fail_stale_trials(study)  # theirs failed and (callback) retried
        with warnings.catch_warnings():  # this step is optuna's optimize loop, heartbeat included
            warnings.filterwarnings(
                "ignore", message="Heartbeat of storage is supposed to be used"
            )
            trial = study.ask()
        state, values, reason = TrialState.COMPLETE, None, ""
        try:
            with _Heartbeat(study._storage, trial._trial_id):
                try:
                    values = objective(trial)
                except optuna.TrialPruned:
                    state = TrialState.PRUNED
                except TrialLogError as exc:
                    state, reason = TrialState.FAIL, f"trial {trial.number} failed: {exc.strerror}"
            if reason:
                log.discard(
                    out, trial.number
                )  # its slices may have been written before its row failed
                with contextlib.suppress(OSError):
                    trial.set_user_attr("fail_reason", reason)
            study.tell(trial, values, state=state)
        except optuna.exceptions.UpdateFinishedTrialError:
            print(
                f"trial {trial.number} was failed meanwhile by another worker (its heartbeat had "
                "stopped); its retry runs it again",
                file=sys.stderr,
                flush=True,
            )
            log.discard(out, trial.number)
            return trial, "LOST"
        except (OSError, ResumableError):
            raise
        except BaseException:  # Ctrl-C, or a bug in the objective: the trial failed
            with contextlib.suppress(Exception):
                study.tell(trial, state=TrialState.FAIL)
            raise
        if reason:
            requeue_failed(study, [trial.number])
            print(f"{reason}; enqueued again", file=sys.stderr, flush=True)
        return trial, state.name
    except OSError as exc:  # the storage's own file (the journal) cannot be written
        if exc.errno not in _UNWRITABLE:
            raise
        raise ResumableError(
            f"cannot write the study's storage in {out}: {exc.strerror or exc}; "
            "free space and run the same command to resume"
        ) from None


class _Heartbeat:
    """While a trial runs on an RDB storage: its heartbeat every heartbeat interval, from a
    thread (the storage rides out a lost connection; any other error ends the thread quietly:
    the trial is then failed as stale and retried)."""

    def __init__(self, storage, trial_id: int):
        self.interval = getattr(storage, "get_heartbeat_interval", lambda: None)()
        self.storage, self.trial_id = storage, trial_id
        self._stop = threading.Event()
        self._thread = None

    def _beat(self):
        while True:
            try:
                self.storage.record_heartbeat(self.trial_id)
            except Exception:  # noqa: BLE001 - see the class docstring
                return
            if self._stop.wait(self.interval):
                return

    def __enter__(self):
        if self.interval:
            self._thread = threading.Thread(
                target=self._beat, name=f"heartbeat of trial id {self.trial_id}", daemon=True
            )
            self._thread.start()
        return self

    def __exit__(self, *exc):
        if self._thread is not None:
            self._stop.set()
            self._thread.join()
        return False
