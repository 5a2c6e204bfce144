"""Volumes of the limited workspaces: the integrals over z of :func:`~.section.limit_section`'s
areas.

The evaluator (:func:`~cdpr_design.workspace.evaluate_workspace`) finds the WCW's
z-extent and volume; the limited areas are then integrated over that extent by the
evaluator's adaptive Simpson quadrature (:func:`~cdpr_design.workspace.quadrature.simpson`,
cos-substituted, Richardson-corrected), every area driving the refinement, on pieces
split at the flat faces (where the WCW's area jumps; 1e-9 of the height either side, as
the evaluator does).  Each limited volume is the evaluator's WCW volume minus the
integral of what the limit removes (``A - A_limited`` on the same nodes): the evaluator
brackets the WCW's changes of type, and the quadrature's errors at those kinks cancel
in the difference.  A limited area can jump inside a piece (a cut that closes off the
home region): the quadrature then refines towards the jump until its share of the
error estimate fits the tolerance.

The interference-free volume is the integral of each cross-section's home region (the
stack of 2-D regions, not the 3-D connected component).  Without a cable radius the
segments remove no area, so it differs from the WCW volume only where a cut separates
the home region from the rest.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation
from ..section import trace_slice
from ..section.minors import face_heights
from ..workspace import evaluate_workspace
from ..workspace.quadrature import simpson
from ..workspace.records import record
from .collisions import collision_polyhedra
from .interference import check_radius
from .lengths import length_limits
from .section import limit_section

__all__ = ["LimitedVolumes", "limited_volumes", "volume_arguments", "KEYS"]

#: The integrated areas, in order.
KEYS = ("wcw", "interference_free", "collision_free", "length_limited", "limited")
#: Flat faces are bracketed at this fraction of the z-extent's height either side.
FACE_BRACKET = 1e-9


@dataclass(frozen=True)
class LimitedVolumes:
    """Volumes [m³] of the WCW and of its limited parts, with the quadrature's error estimates.

    Attributes
    ----------
    wcw : float
        The evaluator's volume
    volumes : dict
        Key of KEYS -> volume (None where the limit does not apply)
    errors : dict
        Key -> error estimate [m³]
    z_range : tuple | None
    heights : int
        Cross-sections integrated
    radius : float
    seconds : float
    """

    wcw: float  # the evaluator's volume
    volumes: dict  # key of KEYS -> volume (None where the limit does not apply)
    errors: dict  # key -> error estimate [m³]
    z_range: tuple | None
    heights: int  # cross-sections integrated
    radius: float
    seconds: float

    def summary(self) -> dict:
        out = {
            "interference_free_volume": self.volumes["interference_free"],
            "collision_free_volume": self.volumes["collision_free"],
            "length_limited_volume": self.volumes["length_limited"],
            "limited_volume": self.volumes["limited"],
            "limited_volume_errors": {
                k: self.errors[k] for k in KEYS if self.volumes[k] is not None
            },
            "limited_heights": self.heights,
            "limited_seconds": self.seconds,
        }
        if self.radius:
            out["cable_radius"] = self.radius
        return out


class _Tracer:
    """Cached exact cross-sections of one orientation (the ``slicer`` the quadrature asks)."""

    def __init__(self, robot, R):
        self.robot, self.R = robot, R
        self.cache: dict[float, object] = {}

    def get(self, tasks):
        for _, z in tasks:
            z = float(z)
            if z not in self.cache:
                self.cache[z] = record(0, trace_slice(self.robot, z, self.R))
        return [self.cache[float(z)] for _, z in tasks]


def volume_arguments(robot, rotation, tol: float, radius: float, lengths) -> tuple:
    """The checked arguments of a limited volume: rotation (3, 3), cable radius [m] and
    length ranges ((m, 2) [m] or None); raises InputError for a bad ``tol``."""
    if not (np.isfinite(tol) and 0 < tol < 1):
        raise InputError(f"tol must satisfy 0 < tol < 1, got {tol}")
    return (
        as_rotation(np.eye(3) if rotation is None else rotation),
        check_radius(radius),
        length_limits(robot, lengths),
    )


def limited_volumes(
    robot,
    rotation=None,
    *,
    tol: float = 1e-3,
    radius: float = 0.0,
    lengths=None,
    home=None,
    workspace=None,
) -> LimitedVolumes:
    """Volumes of the interference-free, collision-free, length-limited and all-limits workspaces.

    Parameters
    ----------
    robot : Robot
    rotation : array_like, shape (3, 3), optional
        One orientation (identity by default).
    tol : float
        Relative tolerance of every volume (the quadrature's error estimate).
    radius : float [m]
        Cable radius (interference strips).
    lengths : [L_min, L_max] or (m, 2) [m], optional
        Length ranges (default: the robot file's).
    home : (x, y) [m], optional
        Home position of the regions in every cross-section (default: each one's centroid).
    workspace : Workspace, optional
        The evaluator's result at this orientation, when already computed.

    Returns
    -------
    LimitedVolumes
    """
    t0 = time.perf_counter()
    R, r, L = volume_arguments(robot, rotation, tol, radius, lengths)
    ws = (
        evaluate_workspace(robot, R, tol=tol, margin_samples=0) if workspace is None else workspace
    )

    applies = {
        "wcw": True,
        "interference_free": True,
        "collision_free": bool(collision_polyhedra(robot, R)),
        "length_limited": L is not None,
        "limited": True,
    }
    if ws.empty or ws.z_range is None:
        vols = {k: (0.0 if applies[k] else None) for k in KEYS}
        return LimitedVolumes(
            0.0, vols, {k: 0.0 for k in KEYS}, None, 0, r, time.perf_counter() - t0
        )
    lo, hi = ws.z_range
    eps = FACE_BRACKET * (hi - lo)
    cuts = sorted(c for c, _ in face_heights(robot, R) if lo + eps < c < hi - eps)
    edges = [lo] + [v for c in cuts for v in (c - eps, c + eps)] + [hi]
    pieces = [(a, b) for a, b in zip(edges[0::2], edges[1::2]) if b > a]
    tracer = _Tracer(robot, R)
    for rec in ws.slices:
        if rec.orientation_id == 0:
            tracer.cache.setdefault(float(rec.z), rec)
    values: dict[float, np.ndarray] = {}

    def integrand(z):
        if z not in values:
            rec = tracer.get([(0, z)])[0]
            if rec.area <= 0:
                values[z] = np.zeros(2 * len(KEYS) - 1)
            else:
                ls = limit_section(robot, rec, R, radius=r, lengths=L, home=home)
                a = rec.area
                kept = np.array(
                    [
                        a,
                        ls.interference_free_area,
                        a if ls.collision_free_area is None else ls.collision_free_area,
                        a if ls.length_limited_area is None else ls.length_limited_area,
                        ls.limited_area,
                    ]
                )
                values[z] = np.concatenate(
                    [kept, a - kept[1:]]
                )  # areas, then what each limit removes
        return values[z].copy()

    # the areas drive the refinement (each to tol of its own volume); what each limit
    # removes is integrated on the same nodes, with its own error estimate
    total, err, nodes = simpson(tracer, [0], pieces, tol, integrand, drive=len(KEYS))
    # ... and taken from the evaluator's volume (which brackets the WCW's changes of type,
    # where a plain quadrature's error estimate fails; the removed areas' kinks remain)
    vols, errs = {"wcw": float(ws.volume)}, {"wcw": float(ws.volume_error)}
    for k, key in enumerate(KEYS[1:], start=len(KEYS)):
        vols[key] = max(float(ws.volume - total[k]), 0.0) if applies[key] else None
        errs[key] = float(ws.volume_error + err[k])
    return LimitedVolumes(
        float(ws.volume), vols, errs, (lo, hi), len(nodes), r, time.perf_counter() - t0
    )
