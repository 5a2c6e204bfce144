"""The objective of a design study: one design -> volume, second objectives, a trial row.

A degenerate design (two identical cables), an empty workspace or a violated constraint
scores a volume of 0 with its reason recorded; it never raises.  Second objectives are
still reported for such designs so that a Pareto front stays well defined.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import CdprError
from ..workspace import evaluate_workspace

__all__ = ["Outcome", "evaluate_design", "min_distance"]


@dataclass
class Outcome:
    """What one trial produced: objective values, the trial row and the slices frame."""

    values: list  # optuna's objective values (volume first)
    row: dict  # columns of the trial log (see log.trial_schema)
    slices: object | None  # pandas DataFrame of the boundary slices, or None


def min_distance(points: np.ndarray) -> tuple[float, int, int]:
    """Smallest distance between distinct rows of ``points`` (n, 3) [m] and the pair (1-based)."""
    d = np.linalg.norm(points[:, None] - points[None], axis=-1)
    same = np.all(points[:, None] == points[None], axis=-1)  # shared anchors are allowed
    d[same] = np.inf
    i, j = np.unravel_index(np.argmin(d), d.shape)
    return float(d[i, j]), int(min(i, j)) + 1, int(max(i, j)) + 1


def evaluate_design(config, design, params: dict, *, name: str = "design") -> Outcome:
    """Evaluate ``params`` of ``design`` (a DesignSpace of ``config``); never raises.

    An unexpected error inside the evaluation (a bug) is recorded as the reason
    "evaluation failed: ..." with a score of 0, so that it cannot stop a study.
    """
    t0 = time.perf_counter()
    row = {"m": design.m, "frame_volume": design.frame_volume(params), "reason": "", "feasible": False,
           "volume": 0.0, "volume_error": 0.0, "z_min": None, "z_max": None, "components": 0, "holes": 0,
           "mean_margin": None, "task_box_fits": None, "task_box_scale": None,
           "orientation_volumes": [0.0] * len(config.orientations), "robot_toml": "", "seconds_evaluation": 0.0}
    slices = None
    try:
        robot = design.robot(params, name=name)
        row["robot_toml"] = robot.to_toml()
        row["reason"] = _distance_violation(robot, config.min_anchor_distance)
        if not row["reason"]:
            slices = _evaluate(config, robot, row)
    except CdprError as exc:
        row["reason"] = f"degenerate design: {exc}"
    except Exception as exc:  # noqa: BLE001 - recorded, see the docstring
        row["reason"] = f"evaluation failed: {type(exc).__name__}: {exc}"
    row["feasible"] = not row["reason"]
    row["seconds_evaluation"] = time.perf_counter() - t0
    score = row["volume"] if row["feasible"] else 0.0
    values = [score] + [row["frame_volume"] if o == "frame_volume" else float(design.m) for o in config.minimise]
    row["objective"] = score
    return Outcome(values=values, row=row, slices=slices if row["feasible"] or row["volume"] > 0 else None)


def _evaluate(config, robot, row: dict):
    """Fill ``row`` from the workspace of ``robot``; return its slices frame (or None)."""
    ws = evaluate_workspace(robot, config.orientations, tol=config.tol, z_range=config.z_range,
                            task_box=config.task_box, margin_samples=config.margin_samples)
    row.update(volume=float(ws.volume), volume_error=float(ws.volume_error), components=int(ws.components),
               holes=int(ws.holes), mean_margin=ws.mean_margin, task_box_fits=ws.task_box_fits,
               task_box_scale=ws.task_box_scale, orientation_volumes=[float(v) for v in ws.orientation_volumes])
    if ws.z_range is not None:
        row["z_min"], row["z_max"] = map(float, ws.z_range)
    row["reason"] = _constraint_violation(config, ws)
    return ws.slices_frame() if config.log_slices else None


def _distance_violation(robot, limit: float) -> str:
    if limit <= 0:
        return ""
    for what, pts in (("base anchors", robot.base), ("platform attachments", robot.platform)):
        d, i, j = min_distance(pts)
        if d < limit:
            return f"{what} {i} and {j} are {d:.4g} m apart (min_anchor_distance = {limit:g} m)"
    return ""


def _constraint_violation(config, ws) -> str:
    if ws.empty:
        return "empty workspace"
    if config.task_box is not None and not ws.task_box_fits:
        return f"task box does not fit (largest scale {ws.task_box_scale:.4g})"
    if config.min_mean_margin is not None and (ws.mean_margin is None or ws.mean_margin < config.min_mean_margin):
        return f"mean closure margin {ws.mean_margin} < min_mean_margin = {config.min_mean_margin:g}"
    return ""
