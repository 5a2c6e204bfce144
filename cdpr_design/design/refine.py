"""Gradient-based polish of a study's best trials (scipy L-BFGS-B on the exact volume gradient).

Each of the K best feasible trials is refined within its design space's bounds
(categorical parameters stay fixed): the objective is the evaluator's volume at the
study's tolerance and orientation set, its gradient :func:`~cdpr_design.gradient.volume_gradient`
chained through the design space; with ``objective.volume = "wfw"`` the WFW volume
(:func:`~cdpr_design.wfw.wfw_volume`, the study's wrench set) and its gradient
:func:`~cdpr_design.gradient.wfw_volume_gradient`.  The limited WFW volume has no gradient
(the limits' own motion is not differentiated): its refinement is refused.

The refined parameters are then run as a new trial of the study (enqueued with
``refined_from``), so they are evaluated, constrained and logged to parquet exactly like
every other trial; the gain is measured on those logged volumes.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..gradient import design_gradient, volume_gradient, wfw_volume_gradient
from ..wfw import wfw_volume
from ..workspace import evaluate_workspace
from . import log
from .config import StudyConfig
from .lifetime import FolderLock
from .objective import Sandbox, distance_violation
from .storage import open_study
from .trial import run_trial, trial_objective

__all__ = ["Refinement", "refine_params", "refine_study", "NO_LIMITED_WFW_GRADIENT"]

#: Why a study whose objective is the limited WFW volume is not refined.
NO_LIMITED_WFW_GRADIENT = (
    'objective.volume = "limited_wfw": the polish follows the exact volume gradient, and the '
    "limited WFW volume has none (the limits' own motion is not differentiated)"
)


@dataclass
class Refinement:
    """One refined trial: where it started and what the new trial logged."""

    from_trial: int
    trial_id: int
    volume_before: float  # logged volume of the unrefined trial [m³]
    volume_after: float  # logged volume of the refined trial [m³] (0 if infeasible)
    iterations: int
    evaluations: int
    seconds: float
    reason: str  # why the refined design is infeasible, or ""

    @property
    def gain(self) -> float:
        return self.volume_after / self.volume_before if self.volume_before > 0 else float("nan")


def refine_params(
    config: StudyConfig, design, params: dict, *, iterations: int = 8, gradient_tol: float = 1e-2
) -> tuple[dict, int, int]:
    """L-BFGS-B from ``params`` (unprefixed); returns (best params seen, iterations, evaluations).

    A point that violates ``min_anchor_distance`` scores no volume and no direction, so
    the line search steps back from it and it is never returned: the box bounds are
    L-BFGS-B's own, the distance constraint is kept this way.
    """
    from scipy.optimize import minimize

    if config.objective_volume == "limited_wfw":
        raise InputError(NO_LIMITED_WFW_GRADIENT)
    free = [
        p for p in design.parameters if not p.choices and p.name not in design.orientation_names
    ]
    names = [p.name for p in free]
    x0 = np.array([params[n] for n in names], dtype=float)
    bounds = [(p.low, p.high) for p in free]
    rotations = design.rotations(params)  # the orientation set stays that of ``params``
    best = {"volume": -np.inf, "params": dict(params)}
    count = [0]

    def full(x):
        out = dict(params)
        out.update({n: float(v) for n, v in zip(names, x)})
        return out

    def f_and_grad(x):
        count[0] += 1
        p = full(x)
        try:
            robot = design.robot(p)
        except Exception:  # a degenerate point: no volume, no direction
            return 0.0, np.zeros_like(x)
        if distance_violation(
            robot, config.min_anchor_distance
        ):  # infeasible: the line search steps back
            return 0.0, np.zeros_like(x)
        if config.objective_volume == "wfw":
            ws = wfw_volume(
                robot,
                rotations if len(rotations) > 1 else rotations[0],
                config.wrench_set,
                tol=config.tol,
                z_range=config.z_range,
            )
        else:
            ws = evaluate_workspace(
                robot, rotations, tol=config.tol, z_range=config.z_range, margin_samples=0
            )
        if ws.volume > best["volume"]:
            best.update(volume=ws.volume, params=p)
        if ws.empty:
            return 0.0, np.zeros_like(x)
        if config.objective_volume == "wfw":
            g = wfw_volume_gradient(
                robot, rotations, config.wrench_set, workspace=ws, tol=gradient_tol
            )
        else:
            g = volume_gradient(robot, rotations, workspace=ws, tol=gradient_tol)
        dp = design_gradient(design, p, g)
        return -ws.volume, -np.array([dp[n] for n in names])

    res = minimize(
        f_and_grad,
        x0,
        jac=True,
        method="L-BFGS-B",
        bounds=bounds,
        options={"maxiter": iterations, "maxfun": 3 * iterations},
    )
    return best["params"], int(res.nit), count[0]


def refine_study(
    results,
    trials: int = 1,
    *,
    storage: str | None = None,
    iterations: int = 8,
    gradient_tol: float = 1e-2,
    progress=None,
) -> list[Refinement]:
    """Refine the ``trials`` best feasible trials of
    the study in ``results`` and log them as trials."""
    folder = Path(results)
    if not (folder / "study.toml").is_file():
        raise InputError(f"{folder}: not a study results folder (no study.toml)")
    if int(trials) != trials or trials < 1:
        raise InputError(f"--trials: expected an integer >= 1, got {trials}")
    config = StudyConfig.from_toml(folder / "study.toml")
    if config.objective_volume == "limited_wfw":
        raise InputError(f"{folder}: {NO_LIMITED_WFW_GRADIENT}")
    rows = log.read_trials(folder)
    rows = (
        rows[rows["feasible"]]
        .sort_values(["objective", "trial_id"], ascending=[False, True])
        .head(trials)
    )
    if rows.empty:
        raise InputError(f"{folder}: no feasible trial to refine")
    with FolderLock(
        folder, shared=storage is not None
    ):  # no run of this machine writes the folder meanwhile
        return _refine_locked(config, folder, rows, storage, iterations, gradient_tol, progress)


def _refine_locked(
    config, folder: Path, rows, storage, iterations: int, gradient_tol: float, progress
) -> list[Refinement]:
    study = open_study(config, folder, storage)
    sandbox = Sandbox()
    objective = trial_objective(config, folder, sandbox)
    done = []
    try:
        for _, row in rows.iterrows():
            t0 = time.perf_counter()
            design = config.designs[int(row["m"])]
            prefix = config.param_prefix(design.m)
            params = {k[len(prefix) :]: v for k, v in json.loads(row["params_json"]).items()}
            if progress:
                progress(f"refining trial {int(row['trial_id'])} (volume {row['volume']:.6g} m³)")
            new, nit, nev = refine_params(
                config, design, params, iterations=iterations, gradient_tol=gradient_tol
            )
            study.enqueue_trial(
                {prefix + k: v for k, v in new.items()},
                user_attrs={"m": design.m, "refined_from": int(row["trial_id"])},
            )
            run_trial(study, objective, folder)
            tid = max(
                t.number
                for t in study.get_trials(deepcopy=False)
                if t.user_attrs.get("refined_from") == int(row["trial_id"])
            )
            logged = log.read_trials(folder)
            after = logged[logged["trial_id"] == tid].iloc[0]
            done.append(
                Refinement(
                    int(row["trial_id"]),
                    tid,
                    float(row["volume"]),
                    float(after["objective"]),
                    nit,
                    nev,
                    time.perf_counter() - t0,
                    after["reason"],
                )
            )
    finally:
        sandbox.close(kill=True)
    return done
