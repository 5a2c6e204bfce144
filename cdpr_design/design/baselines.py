"""Starting designs for every cable count of a study.

A study's ``baselines`` are robots (library names or files) fitted to its frame and
platform box (:func:`~cdpr_design.design.space.fit_to_boxes`) and projected onto its
design space. A fitted robot can break the study's constraints (two anchors closer than
``min_anchor_distance``) or become degenerate (two identical cables), and a cable count
may have no baseline at all. For every cable count of the study without a usable one,
:func:`study_baselines` derives one from each usable baseline of a smaller count (from
the nearest larger count when there is none):

* **more cables**: the baseline's cables plus new ones, each anchor and attachment the
  point of the design space farthest from those already placed (adding cables never
  shrinks the wrench-closure workspace);
* **fewer cables**: the baseline less, one at a time, the cable whose removal keeps the
  largest workspace (coarse volumes, tol 1e-2).

The derived robot is then projected onto the design space of its count, which may move
its anchors (the layout rule assigns posts and faces to cables in turn), so its volume
is what its trial measures. Each derived baseline is labelled with how it was made
("IPAnema 2 + 2 cables", "IPAnema 2 without cable 5").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CdprError
from ..io import load_robot
from ..robot import Robot
from .objective import distance_violation
from .space import fit_to_boxes

__all__ = ["Baseline", "study_baselines", "with_more_cables", "with_fewer_cables"]

#: Random design-space points the new anchors and attachments are chosen from.
CANDIDATES = 4000
#: Relative tolerance of the coarse volumes that choose the cable to remove.
REMOVAL_TOL = 1e-2


@dataclass(frozen=True)
class Baseline:
    """A starting design of one cable count.

    Attributes
    ----------
    label : str
        The robot's name, or how it was derived from one.
    m : int
        Cable count.
    params : dict
        Its parameters in the design space of ``m`` cables.
    residual : float
        RMS distance [m] from the projected design to the fitted robot.
    derived : bool
        True when derived from a baseline of another cable count.
    """

    label: str
    m: int
    params: dict
    residual: float
    derived: bool = False


def _candidates(design, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Anchor (k, 3) and attachment (k, 3) positions [m] the design space can take."""
    rng = np.random.default_rng(seed)
    base, platform = [], []
    while sum(len(b) for b in base) < CANDIDATES:
        p = {
            q.name: int(rng.integers(len(q.choices)))
            if q.choices
            else float(rng.uniform(q.low, q.high))
            for q in design.parameters
        }
        b, v, _ = design.points(p)
        base.append(b)
        platform.append(v)
    return np.vstack(base), np.vstack(platform)


def _farthest(points: np.ndarray, placed: np.ndarray) -> np.ndarray:
    """The point of ``points`` farthest from every point of ``placed``."""
    d = np.min(np.linalg.norm(points[:, None] - placed[None], axis=-1), axis=1)
    return points[int(np.argmax(d))]


def _geometry(robot: Robot, base: np.ndarray, platform: np.ndarray, name: str) -> Robot:
    """A robot of ``robot``'s frame with other cables (per-cable data such as tension
    ranges and names do not carry over)."""
    return Robot(base=base, platform=platform, name=name, frame=robot.frame, source=robot.source)


def with_more_cables(robot: Robot, m: int, design) -> Robot:
    """``robot`` plus ``m - robot.m`` cables placed farthest from the anchors and the
    attachments already placed, at positions of the design space of ``m`` cables."""
    base_pts, plat_pts = _candidates(design)
    base, platform = robot.base.copy(), robot.platform.copy()
    for _ in range(m - robot.m):
        base = np.vstack([base, _farthest(base_pts, base)])
        platform = np.vstack([platform, _farthest(plat_pts, platform)])
    k = m - robot.m
    return _geometry(robot, base, platform, f"{robot.name} + {k} cable{'s' if k > 1 else ''}")


def with_fewer_cables(robot: Robot, m: int) -> Robot:
    """``robot`` less ``robot.m - m`` cables, each time the one whose removal keeps the
    largest workspace (tol :data:`REMOVAL_TOL`)."""
    from ..workspace import evaluate_workspace

    removed = []
    keep = list(range(robot.m))
    while len(keep) > m:
        best = None
        for i in range(len(keep)):
            rest = keep[:i] + keep[i + 1 :]
            try:
                r = _geometry(robot, robot.base[rest], robot.platform[rest], robot.name)
                v = evaluate_workspace(r, tol=REMOVAL_TOL, margin_samples=0).volume
            except CdprError:
                continue
            if best is None or v > best[0]:
                best = (v, i)
        if best is None:
            raise CdprError(f"{robot.name}: no cable can be removed without a degenerate robot")
        removed.append(keep.pop(best[1]) + 1)
    label = ", ".join(map(str, removed))
    return _geometry(
        robot,
        robot.base[keep],
        robot.platform[keep],
        f"{robot.name} without cable{'s' if len(removed) > 1 else ''} {label}",
    )


def _keeps_constraints(config, design, params: dict) -> bool:
    """Whether the design of ``params`` is a robot (no two identical cables) that keeps
    ``min_anchor_distance``."""
    try:
        return not distance_violation(design.robot(params), config.min_anchor_distance)
    except CdprError:
        return False


def study_baselines(config, derived_before=()) -> list[Baseline]:
    """The study's baselines, fitted and projected, then derived ones for every cable
    count of the study without a usable baseline (see the module docstring), except the
    counts in ``derived_before`` (a resumed study has them already)."""
    out, usable = [], {}
    for spec in config.baselines:
        robot = load_robot(spec)
        design = config.designs[robot.m]
        params, residual = design.project(fit_to_boxes(robot, design.frame, design.platform))
        out.append(Baseline(robot.name, robot.m, params, residual))
        if _keeps_constraints(config, design, params):
            usable.setdefault(robot.m, robot)
    if not usable:
        return out
    for m in config.cable_counts:
        if m in usable or m in derived_before:
            continue
        smaller = [k for k in sorted(usable) if k < m]
        for source_m in smaller or [min(usable, key=lambda k: (abs(k - m), k))]:
            derived = _derived(config, usable[source_m], m)
            if derived is not None:
                out.append(derived)
    return out


def _derived(config, source: Robot, m: int) -> Baseline | None:
    """The baseline of ``m`` cables derived from the library robot ``source`` (None when
    its projection breaks the constraints)."""
    design, home = config.designs[m], config.designs[source.m]
    fitted = fit_to_boxes(source, home.frame, home.platform)
    robot = with_more_cables(fitted, m, design) if m > source.m else with_fewer_cables(fitted, m)
    params, residual = design.project(robot)
    if not _keeps_constraints(config, design, params):
        return None
    return Baseline(robot.name, m, params, residual, derived=True)
