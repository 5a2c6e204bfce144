"""The best design of a study, read from its parquet trial log (no optuna needed)."""

from __future__ import annotations

import shlex
import tomllib
from pathlib import Path

import numpy as np

from ..errors import InputError
from . import log
from .config import StudyConfig

__all__ = ["best_design", "pareto_mask"]


def pareto_mask(values: np.ndarray, directions=None) -> np.ndarray:
    """Non-dominated rows of ``values`` (n, k); ``directions`` ("maximize"/"minimize" per
    column, optuna's words) default to column 0 maximised, the others minimised."""
    v = np.asarray(values, dtype=float).copy()
    if directions is None:
        directions = ["maximize"] + ["minimize"] * (v.shape[1] - 1)
    v[:, [d == "maximize" for d in directions]] *= -1  # all minimised
    le = np.all(v[:, None] <= v[None], axis=-1)
    lt = np.any(v[:, None] < v[None], axis=-1)
    dominated = np.any(le & lt, axis=0)  # row j dominated by some row i
    return ~dominated


def best_design(results, robot_file=None) -> dict:
    """The feasible complete trial of largest objective volume (on the Pareto front when
    multi-objective; the objective is the WCW volume unless ``objective.volume`` says otherwise).

    Returns a dict with ``trial_id, volume`` (the WCW's), ``objective, m, baseline, values,
    pareto_size, robot_toml``,
    ``orientations_toml`` (the trial's orientation set, ``rpy = [...]``, when the study
    varies it; else None) and ``reproduce``: the ``cdpr-design volume`` command that
    recomputes the volume from ``robot_file`` (default ``best.toml`` in the folder) and,
    for a varied set, ``ROBOT_orientations.toml`` beside it.
    """
    import tomli_w

    folder = Path(results)
    if not (folder / "study.toml").is_file():
        raise InputError(f"{folder}: not a study results folder (no study.toml)")
    config = StudyConfig.from_toml(folder / "study.toml")
    trials = log.read_trials(folder)
    trials = trials[trials["feasible"] & (trials["state"] == "COMPLETE")]
    if trials.empty:
        raise InputError(f"{folder}: no feasible complete trial yet")
    values = np.array(trials["values"].tolist(), dtype=float)
    front = pareto_mask(values, config.directions)
    pick = trials[front].sort_values(["objective", "trial_id"], ascending=[False, True]).iloc[0]
    study = tomllib.loads((folder / "study.toml").read_text(encoding="utf-8"))
    ev = study.get("evaluation", {})
    robot_file = Path(robot_file) if robot_file is not None else folder / "best.toml"
    orientations_file, orientations_toml = folder / "orientations.toml", None
    if config.orientation_space.variable:
        prefix = config.param_prefix(int(pick["m"]))
        params = {k[len(prefix) :]: v for k, v in log.trial_params(pick).items()}
        orientations_toml = tomli_w.dumps(config.orientation_space.table(params))
        orientations_file = robot_file.with_name(robot_file.stem + "_orientations.toml")
    cmd = [
        "cdpr-design",
        "volume",
        str(robot_file),
        "--orientations",
        str(orientations_file),
        "--tol",
        repr(ev.get("tol", 1e-3)),
    ]
    if "z_range" in ev:
        cmd += ["--z-range", *map(repr, ev["z_range"])]
    return {
        "trial_id": int(pick["trial_id"]),
        "volume": float(pick["volume"]),
        "objective": float(pick["objective"]),
        "m": int(pick["m"]),
        "baseline": pick["baseline"] if isinstance(pick["baseline"], str) else None,
        "values": [float(x) for x in pick["values"]],
        "pareto_size": int(front.sum()),
        "robot_toml": pick["robot_toml"],
        "orientations_toml": orientations_toml,
        "orientations_file": str(orientations_file),
        "reproduce": shlex.join(cmd),
    }
