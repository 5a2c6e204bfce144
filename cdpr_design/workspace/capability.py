"""Orientation capability: the largest tilt for which a task box stays in the workspace.

The capability is the largest angle ``a`` such that the task box lies in the workspace of
every orientation ``Rot(e, theta) M`` with ``e`` the x, y or z axis, ``|theta| <= a`` and
``M`` the mounting rotation: six one-parameter families ``Rot(e, +-theta) M``. Each family
is proven on the whole range [0, a] at once (:func:`cdpr_design.certify.box_in_workspace`
with a tilt range; an undecided answer does not fit), so a proof at ``a`` holds at every
smaller angle and the bisection below the smallest angle found so far is exact: no
orientation between sampled ones is assumed. The result ``a`` fits, and ``a + step``
(if within ``max_angle``) does not.

:func:`box_scale` measures the fit on traced cross-sections instead: it samples the
heights, rejects at the first height where the rectangle does not fit, and otherwise
refines the binding height by a golden-section search.
"""

from __future__ import annotations

import numpy as np

from ..certify import box_in_workspace
from ..errors import InputError
from ..section import trace_slice
from .descriptors import golden_minimum, rect_scale
from .records import geometry, record

__all__ = ["tilt_capability", "box_scale"]

#: Heights of the box sampled before the golden-section search.
HEIGHTS = 7
#: Golden-section steps about the binding height (its bracket shrinks by 0.618 per step).
GOLDEN_STEPS = 12
#: Cross-sections are traced in the rectangle scaled by this about its centre only: the
#: scale found is at most this (enough to decide a fit, and much cheaper to trace than
#: the whole bounds).
WINDOW = 1.25
#: The six tilt families: (axis, sign).
FAMILIES = tuple((axis, sign) for axis in range(3) for sign in (1, -1))


def box_scale(robot, box, rotation, *, stop_below: float = 1.0) -> float:
    """Largest scale about its centre of the rectangle of ``box`` inside the cross-sections
    of the WCW at ``rotation``, minimised over the box's heights, and capped at ``WINDOW``.

    ``box`` is (xmin, xmax, ymin, ymax, zmin, zmax) [m].  Returns as soon as a sampled
    height gives at most ``stop_below`` (that value, an upper bound of the scale).
    """
    box = np.asarray(box, dtype=float)
    c, h = (box[0::2] + box[1::2]) / 2, np.maximum((box[1::2] - box[0::2]) / 2, 1e-12)
    R = np.asarray(rotation, dtype=float)
    window = (
        c[0] - WINDOW * h[0],
        c[0] + WINDOW * h[0],
        c[1] - WINDOW * h[1],
        c[1] + WINDOW * h[1],
    )

    def scale(z: float) -> float:
        sl = trace_slice(robot, z, R, bounds=window, prune=True)
        return rect_scale(geometry(record(0, sl)), c[:2], h[:2])

    zs = np.linspace(box[4], box[5], HEIGHTS) if box[5] > box[4] else np.array([box[4]])
    vals = []
    for z in zs:
        vals.append(scale(float(z)))
        if vals[-1] <= stop_below:
            return vals[-1]
    if len(zs) == 1:
        return vals[0]
    k = int(np.argmin(vals))
    return min(
        vals[k],
        golden_minimum(
            scale, zs[max(k - 1, 0)], zs[min(k + 1, len(zs) - 1)], GOLDEN_STEPS, stop_below
        ),
    )


def tilt_capability(
    robot, box, *, mount=None, max_angle: float = 30.0, step: float = 0.25
) -> tuple[float, int]:
    """Largest tilt [deg] in [0, max_angle], to ``step``, for which ``box`` fits (module
    docstring).

    Parameters
    ----------
    robot : Robot
    box : (xmin, xmax, ymin, ymax, zmin, zmax) [m]
    mount : rotation (3, 3), optional
        The mounting rotation M (default: the identity).
    max_angle, step : float [deg]

    Returns
    -------
    (angle, tests): the angle [deg] (-1 when the box does not fit even at ``M`` itself) and
    the number of certificates made (one per orientation range, and one for ``M``).
    """
    if not (
        np.isfinite(max_angle)
        and 0 < max_angle <= 90
        and np.isfinite(step)
        and 0 < step <= max_angle
    ):
        raise InputError(
            f"tilt capability: expected 0 < step <= max_angle <= 90 deg, got step {step}, "
            f"max_angle {max_angle}"
        )
    M = np.eye(3) if mount is None else np.asarray(mount, dtype=float)
    tests = [0]

    def fits(axis: int, sign: int, angle: float) -> bool:
        """The box proven inside for every tilt in [0, angle] of the family."""
        tests[0] += 1
        span = (0.0, angle) if sign > 0 else (-angle, 0.0)
        return box_in_workspace(robot, box, M, tilt=("xyz"[axis], *span)).inside

    tests[0] += 1
    if not box_in_workspace(robot, box, M).inside:
        return -1.0, tests[0]
    cap = float(max_angle)
    for axis, sign in FAMILIES:
        if fits(axis, sign, cap):
            continue
        lo, hi = 0.0, cap  # fits at lo (M itself), not at hi
        while hi - lo > step:
            mid = 0.5 * (lo + hi)
            if fits(axis, sign, mid):
                lo = mid
            else:
                hi = mid
        cap = lo
    return cap, tests[0]
