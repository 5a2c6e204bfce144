"""The best design of a study, read from its parquet trial log (no optuna needed)."""

from __future__ import annotations

import shlex
import tomllib
from pathlib import Path

import numpy as np

from ..errors import InputError
from . import log

__all__ = ["best_design", "pareto_mask"]


def pareto_mask(values: np.ndarray) -> np.ndarray:
    """Non-dominated rows of ``values`` (n, k): column 0 maximised, the others minimised."""
    v = np.asarray(values, dtype=float).copy()
    v[:, 0] = -v[:, 0]  # all minimised
    le = np.all(v[:, None] <= v[None], axis=-1)
    lt = np.any(v[:, None] < v[None], axis=-1)
    dominated = np.any(le & lt, axis=0)  # row j dominated by some row i
    return ~dominated


def best_design(results) -> dict:
    """The feasible complete trial of largest volume (on the Pareto front when multi-objective).

    Returns a dict with ``trial_id, volume, m, baseline, values, pareto_size, robot_toml``
    and ``reproduce``: the ``cdpr-design volume`` command that recomputes the volume.
    """
    folder = Path(results)
    if not (folder / "study.toml").is_file():
        raise InputError(f"{folder}: not a study results folder (no study.toml)")
    trials = log.read_trials(folder)
    trials = trials[trials["feasible"] & (trials["state"] == "COMPLETE")]
    if trials.empty:
        raise InputError(f"{folder}: no feasible complete trial yet")
    values = np.array(trials["values"].tolist(), dtype=float)
    front = pareto_mask(values)
    pick = trials[front].sort_values(["volume", "trial_id"], ascending=[False, True]).iloc[0]
    study = tomllib.loads((folder / "study.toml").read_text(encoding="utf-8"))
    ev = study.get("evaluation", {})
    robot_file = folder / "best.toml"
    cmd = ["cdpr-design", "volume", str(robot_file), "--orientations", str(folder / "orientations.toml"),
           "--tol", repr(ev.get("tol", 1e-3))]
    if "z_range" in ev:
        cmd += ["--z-range", *map(repr, ev["z_range"])]
    return {"trial_id": int(pick["trial_id"]), "volume": float(pick["volume"]), "m": int(pick["m"]),
            "baseline": pick["baseline"] if isinstance(pick["baseline"], str) else None,
            "values": [float(x) for x in pick["values"]], "pareto_size": int(front.sum()),
            "robot_toml": pick["robot_toml"], "reproduce": shlex.join(cmd)}
