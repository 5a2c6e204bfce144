"""The limited wrench-feasible workspace: the WFW cut by interference, collisions and lengths.

Each WFW cross-section (:func:`~cdpr_design.wfw.trace_wfw_slice`: exact arcs, or rows) is
cut like a WCW cross-section (:func:`~.section.limit_section`): on the exact arcs (the
WFW's own terms, :mod:`.arcs`), so the limited WFW area is exact to rounding; a row-wise
cross-section on its polygon, the limited area the WFW area minus what the limits remove
from that polygon.  The
areas are integrated over the WFW's z-range by the evaluator's adaptive Simpson
quadrature, the WFW and limited areas driving the refinement; the volume is the WFW
volume minus the integral of what the limits remove (as :mod:`~cdpr_design.limits.volume` does
for the WCW).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..wfw import trace_wfw_slice, wfw_volume
from ..wfw.trace import CoverMemo
from ..workspace.quadrature import simpson
from .section import limit_section
from .volume import volume_arguments

__all__ = ["LimitedWfw", "limited_wfw_volume"]


@dataclass(frozen=True)
class LimitedWfw:
    """Volumes [m³] of the WFW and of its limited part, with error estimates."""

    wfw: float
    wfw_error: float
    limited: float
    limited_error: float
    z_range: tuple | None
    heights: int
    seconds: float


class _WfwSlices:
    """Cached WFW cross-sections as cross-section records (the ``slicer`` the quadrature asks)."""

    def __init__(self, robot, R, wrench_set, area_tol, known):
        self.robot, self.R, self.wrench_set, self.area_tol = robot, R, wrench_set, area_tol
        self.cache = dict(known)
        self.memo = CoverMemo()  # the cover's values, reused between nearby heights

    def get(self, tasks):
        for _, z in tasks:
            z = float(z)
            if z not in self.cache:
                self.cache[z] = trace_wfw_slice(
                    self.robot, z, self.R, self.wrench_set, tol=self.area_tol, memo=self.memo
                )
        return [self.cache[float(z)] for _, z in tasks]


def limited_wfw_volume(
    robot,
    rotation=None,
    wrench_set=None,
    *,
    tol: float = 1e-3,
    radius: float = 0.0,
    lengths=None,
    home=None,
    z_range=None,
) -> LimitedWfw:
    """Volume of the WFW at one orientation and of its part free of every limit (module docstring).

    Parameters
    ----------
    robot : Robot
    rotation : array_like, shape (3, 3), optional
    wrench_set : WrenchSet, optional
    tol : float
        Relative tolerance of both volumes.
    radius : float [m]
        Cable radius (interference strips).
    lengths : [L_min, L_max] or (m, 2) [m], optional
    home : (x, y) [m], optional
        The region kept in each cross-section (default: its centroid).
    z_range : (zmin, zmax) [m], optional
        Restrict to these heights.
    """
    t0 = time.perf_counter()
    R, r, L = volume_arguments(robot, rotation, tol, radius, lengths)
    wv = wfw_volume(robot, R, wrench_set, tol=tol, z_range=z_range)
    if wv.empty or wv.z_range is None:
        return LimitedWfw(0.0, 0.0, 0.0, 0.0, None, 0, time.perf_counter() - t0)
    slices = _WfwSlices(robot, R, wrench_set, tol / 4, wv.slices)

    def integrand(z):
        sl = slices.get([(0, z)])[0]
        if sl.empty or sl.geometry is None or sl.geometry.is_empty:
            return np.zeros(3)
        kept = limit_section(robot, sl, R, radius=r, lengths=L, home=home).limited_area
        return np.array([sl.area, kept, sl.area - kept])

    total, err, nodes = simpson(slices, [0], [wv.z_range], tol, integrand, drive=2)
    limited = max(float(wv.volume - total[2]), 0.0)
    return LimitedWfw(
        float(wv.volume),
        float(wv.volume_error),
        limited,
        float(wv.volume_error + err[2]),
        tuple(wv.z_range),
        len(nodes),
        time.perf_counter() - t0,
    )
