"""What the robustness and candidate-curve harnesses check on one case.

:func:`check` traces a :class:`~cdpr_design.testing.cases.Case` as the evaluators trace it
(``trace_slice``'s default: candidate curves from ``PRUNE_FROM_M`` cables, but every curve
on a plane of few components and below) and lists its
problems: the tracer raises, emits a warning (logging or Python), returns a non-finite
area or point, leaves boundary pieces unclosed, or its area lies outside the error of
:func:`~cdpr_design.testing.reference.reference_area`, a grid of the null-space point test
(zoomed onto the traced loops when a thin cross-section slips between its cells).

:func:`differences` compares the candidate curves' cross-section with the exhaustive
arrangement's (``trace_slice(..., prune=True)`` against ``prune=False``): the same area
(to 1e-10 relative), the same loops (count, holes) and the same arcs (kind, 6-sets,
place) longer than :data:`SHORT` of the bounds.  :func:`summary` records what it compares,
so that an exhaustive arrangement too slow to repeat can be compared from a file.
"""

from __future__ import annotations

import logging
import warnings

import numpy as np

from cdpr_design.rotation import rpy

from .reference import reference_area

__all__ = ["check", "SHORT", "summary", "differences", "compare"]

#: Arcs shorter than this fraction of the bounds are compared through the area only: the
#: sub-millimetre corner arcs next to flat faces come and go with the arrangement's
#: rounding (a known limit) and change no area above 1e-10.
SHORT = 1e-3


class _Count(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.messages = []

    def emit(self, record):
        self.messages.append(record.getMessage())


def check(case) -> list[str]:
    """Problems of one case (empty when it passes).

    Parameters
    ----------
    case : cdpr_design.testing.cases.Case

    Returns
    -------
    list of str
        Each starts with its category (``"exception"``, ``"warning"``, ``"nan"``,
        ``"unclosed"`` or ``"area"``) and a colon.
    """
    from cdpr_design.section.trace import trace_slice

    R = rpy(*case.rpy)
    handler = _Count()
    logger = logging.getLogger("cdpr_design")
    logger.addHandler(handler)
    problems = []
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = trace_slice(case.robot, case.z, R)  # as the evaluators trace: the default
    except Exception as exc:  # noqa: BLE001 - every failure is a finding
        return [f"exception: {type(exc).__name__}: {exc}"]
    finally:
        logger.removeHandler(handler)
    if handler.messages or caught:
        problems.append(
            "warning: " + "; ".join(handler.messages + [str(w.message) for w in caught])[:200]
        )
    if not np.isfinite(s.area) or any(not np.all(np.isfinite(lp.points)) for lp in s.loops):
        problems.append("nan")
    if s.dangling:
        problems.append(f"unclosed: {s.dangling} pieces")
    ref, err = reference_area(case.robot, case.z, R, s.bounds)
    if np.isfinite(s.area) and abs(s.area - ref) > err and s.loops:
        # a thin cross-section the grid steps over: look again, zoomed on the traced loops
        # (the tracer only says where to look; every sample is the point test's)
        pts = np.concatenate([lp.points for lp in s.loops])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        pad = 0.05 * (hi - lo) + 1e-9 * case.robot.length_scale
        zoom = (lo[0] - pad[0], hi[0] + pad[0], lo[1] - pad[1], hi[1] + pad[1])
        inside_zoom, err_zoom = reference_area(case.robot, case.z, R, zoom)
        outside = ref - reference_area(case.robot, case.z, R, s.bounds, mask=zoom)[0]
        ref, err = inside_zoom + max(outside, 0.0), err_zoom + err * (outside > 0)
    if np.isfinite(s.area) and abs(s.area - ref) > err:
        problems.append(f"area: traced {s.area:.9g} vs grid {ref:.9g} ± {err:.3g}")
    return problems


def summary(s, max_points: int | None = None) -> dict:
    """What :func:`differences` compares of a cross-section, JSON-ready.

    Parameters
    ----------
    s : cdpr_design.Slice
    max_points : int, optional
        For a recorded reference: thin each arc's polyline to about this many of its
        points (which lie on the exact arc), rounded to 1e-9 m.

    Returns
    -------
    dict
        ``area`` [m^2], ``dangling`` (unclosed pieces), ``holes`` (the loops' hole flags),
        ``scale`` (the bounds' size [m]) and ``arcs``: the arcs longer than :data:`SHORT`
        of it, each with ``kind``, ``sets`` ([orientation, 6-set] pairs) and ``points`` [m].
    """
    scale = max(s.bounds[1] - s.bounds[0], s.bounds[3] - s.bounds[2])
    arcs = []
    for lp in s.loops:
        for a in lp.arcs:
            if np.sum(np.hypot(*np.diff(a.points, axis=0).T)) >= SHORT * scale:
                pts = a.points
                if max_points is not None and len(pts) > max_points:
                    pts = np.round(
                        pts[
                            np.unique(np.linspace(0, len(pts) - 1, max_points).round().astype(int))
                        ],
                        9,
                    )
                sets = sorted(
                    [int(o), [int(i) for i in c]]
                    for o, c in zip(a.orientations or (0,) * len(a.combinations), a.combinations)
                )
                arcs.append(
                    dict(kind=a.kind, sets=sets, points=np.asarray(pts, dtype=float).tolist())
                )
    return dict(
        area=float(s.area),
        dangling=int(s.dangling),
        holes=sorted(bool(lp.hole) for lp in s.loops),
        scale=float(scale),
        arcs=arcs,
    )


def _distance(p, polyline) -> float:
    """Distance [m] from a point to a polyline (k, 2)."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a
    t = np.clip(
        np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-300), 0.0, 1.0
    )
    return float(np.min(np.hypot(*(a + t[:, None] * d - p).T)))


#: The area's absolute rounding floor, in units of eps times the squared size of the bounds.
AREA_FLOOR = 4.0


def differences(pruned, full) -> list[str]:
    """Where the pruned cross-section differs from the exhaustive one (empty: the same).

    Compared: the area (1e-10 relative, above the area's rounding floor ``AREA_FLOOR``
    times eps times the squared size of the bounds: the Green terms of the arcs are
    products of coordinates of that size), closure, the loops (count, holes) and their arcs
    longer than :data:`SHORT` of the bounds (kind, the same 6-sets: every curve that
    contains it, the middle within SHORT of the other arc).

    Parameters
    ----------
    pruned, full : cdpr_design.Slice or dict
        Each a traced cross-section or its :func:`summary` (a recorded exhaustive
        arrangement).

    Returns
    -------
    list of str
        Each starts with its category (``"area"``, ``"unclosed"``, ``"loops"``, ``"arc"``).
    """
    pruned, full = (x if isinstance(x, dict) else summary(x) for x in (pruned, full))
    out = []
    floor = AREA_FLOOR * np.finfo(float).eps * full["scale"] ** 2
    if abs(pruned["area"] - full["area"]) > 1e-10 * max(full["area"], 1e-300) + floor:
        out.append(f"area: pruned {pruned['area']!r} vs exhaustive {full['area']!r}")
    if pruned["dangling"] or full["dangling"]:
        out.append(f"unclosed: pruned {pruned['dangling']}, exhaustive {full['dangling']}")
    if pruned["holes"] != full["holes"]:
        out.append(f"loops: pruned {pruned['holes']} vs exhaustive {full['holes']} (holes)")
        return out
    scale = full["scale"]
    mine, theirs = (
        [
            (a["kind"], {(o, tuple(c)) for o, c in a["sets"]}, np.asarray(a["points"]))
            for a in x["arcs"]
        ]
        for x in (pruned, full)
    )
    for these, those, label in ((theirs, mine, "exhaustive"), (mine, theirs, "pruned")):
        for kind, sets, pts in these:
            mid = pts[len(pts) // 2]
            if not any(
                k == kind and sets == s2 and _distance(mid, p2) <= SHORT * scale
                for k, s2, p2 in those
            ):
                out.append(f"arc: the {label} {kind} of {sorted(sets)[:2]} at {mid} has no match")
    return out


def compare(robot, z: float, R) -> list[str]:
    """Trace with and without candidate selection; the :func:`differences`."""
    from cdpr_design.section.trace import trace_slice

    return differences(
        trace_slice(robot, z, R, prune=True), trace_slice(robot, z, R, exhaustive=True)
    )
