"""Checks of one traced cross-section against the independent references.

Each check raises :class:`AssertionError` saying what failed and where: loops close and
run counter-clockwise (holes clockwise), arcs lie on their curves (distance bounds from
determinants evaluated directly, or exactly where floating point gives 0 / 0), the
workspace lies on the left of every arc (Theorem 1 at points either side), "bound" arcs
lie on the bounds, and the area agrees with the grid bracket and with the row-wise
reference of :mod:`cdpr_design.testing.reference`.  :func:`validate` runs them all.
"""

from __future__ import annotations

import numpy as np

from .reference import (
    RowFrame,
    curve_distance,
    exact_distance_along,
    frame_scale,
    grid_bracket,
    inside,
    row_area,
    slice_hints,
    tangency_points,
)

__all__ = [
    "CURVE_TOL",
    "arc_curve_distances",
    "check_curves",
    "check_sides",
    "shoelace",
    "check_loops",
    "check_bound_arcs",
    "assert_row_area",
    "assert_grid",
    "validate",
]

#: Largest distance [m] of a traced arc point from its curve.
CURVE_TOL = 1e-9


def arc_curve_distances(robot, z, R, arc, L):
    """Distance bound of every point of ``arc`` to the curve of ``arc.combination`` [m]."""
    pts = arc.points
    d, _, _ = curve_distance(robot, R, arc.combination, pts, z, 1e-4 * L)
    bad = np.flatnonzero(~(d < CURVE_TOL))
    if len(bad):
        # 0/0 in floating point (double component, singular point, vertex at a node):
        # exact cubic along the polyline normal
        tang = np.gradient(pts, axis=0) if len(pts) > 1 else np.array([[1.0, 0.0]])
        for i in bad:
            t = tang[i] / np.linalg.norm(tang[i])
            d[i] = exact_distance_along(
                robot, R, arc.combination, pts[i], (-t[1], t[0]), z, 1e-3 * L
            )
    return d


def check_curves(s, robot, z, R):
    """Every point of every non-bound arc lies within :data:`CURVE_TOL` of its 6-set's curve."""
    L = frame_scale(robot)
    for k, lp in enumerate(s.loops):
        for j, arc in enumerate(lp.arcs):
            if arc.kind == "bound":
                continue
            assert len(arc.combination) == 6 and all(1 <= c <= robot.m for c in arc.combination)
            d = arc_curve_distances(robot, z, R, arc, L)
            i = int(np.argmax(d))
            assert d[i] < CURVE_TOL, (
                f"loop {k} arc {j} ({arc.kind}, S={arc.combination}): point {i}/{len(d)} "
                f"{arc.points[i].tolist()} is {d[i]:.3g} m from its curve"
            )


def check_sides(s, robot, z, R, per_arc=12, rel_delta=1e-6, ends=100):
    """At points away from the arc ends (``ends`` steps of delta), the WCW is on the left
    (travel order), not the right."""
    L = frame_scale(robot)
    delta = rel_delta * L
    pts_all, normals, where = [], [], []
    for k, lp in enumerate(s.loops):
        for j, arc in enumerate(lp.arcs):
            if arc.kind == "bound" or len(arc.points) < 5:
                continue
            p = arc.points
            seg = np.linalg.norm(np.diff(p, axis=0), axis=1)
            arclen = np.concatenate([[0.0], np.cumsum(seg)])
            ok = (arclen > ends * delta) & (arclen < arclen[-1] - ends * delta)
            idx = np.flatnonzero(ok[1:-1]) + 1
            if not len(idx):
                continue
            idx = idx[np.linspace(0, len(idx) - 1, min(per_arc, len(idx))).astype(int)]
            t = p[idx + 1] - p[idx - 1]
            t /= np.linalg.norm(t, axis=1, keepdims=True)
            pts_all.append(p[idx])
            normals.append(np.column_stack([-t[:, 1], t[:, 0]]))
            where += [(k, j, int(i)) for i in idx]
    if not pts_all:
        return 0
    p, n = np.concatenate(pts_all), np.concatenate(normals)
    # REF_TOL, not the default: where two boundary lines are factors of one curve the
    # margin is quadratic near their corner, and the default tolerance's undecided zone
    # (x - a)(b - y) ~ 1e-9 L^2 reaches past delta along the sides
    left = inside(robot, p + delta * n, z, R, s.bounds, method="hyperplane")
    right = inside(robot, p - delta * n, z, R, s.bounds, method="hyperplane")
    bad = np.flatnonzero(~left | right)
    assert not len(bad), (
        f"{len(bad)}/{len(p)} boundary points without the WCW on exactly their left, e.g. "
        + "; ".join(
            f"loop {where[i][0]} arc {where[i][1]} point {where[i][2]} {p[i].tolist()}: "
            f"left={left[i]} right={right[i]}"
            for i in bad[:3]
        )
    )
    return len(p)


def shoelace(p):
    """Signed area [m^2] of a closed polyline (k, 2): positive counter-clockwise."""
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def check_loops(s):
    """Loops close (no dangling piece, consecutive arcs meet), outer loops run
    counter-clockwise and holes clockwise, and the slice's area and counts are its loops'."""
    assert s.dangling == 0, f"{s.dangling} dangling boundary pieces"
    total = 0.0
    for k, lp in enumerate(s.loops):
        a = shoelace(lp.points)
        if lp.hole:
            assert a < 0 and lp.area < 0, f"hole {k} not clockwise (shoelace {a}, area {lp.area})"
        else:
            assert a > 0 and lp.area > 0, (
                f"outer loop {k} not counter-clockwise (shoelace {a}, area {lp.area})"
            )
        assert abs(a - lp.area) <= 1e-3 * abs(lp.area) + 1e-12, (
            f"loop {k}: polyline area {a} vs exact {lp.area}"
        )
        assert lp.arcs, f"loop {k} has no arcs"
        # the arcs chain the loop: consecutive arcs share their end points
        for j, arc in enumerate(lp.arcs):
            nxt = lp.arcs[(j + 1) % len(lp.arcs)]
            gap = np.linalg.norm(arc.points[-1] - nxt.points[0])
            assert gap <= 1e-9 * max(1.0, float(np.abs(lp.points).max())), (
                f"loop {k}: arcs {j} and {j + 1} do not meet ({gap:.3g} m)"
            )
        total += lp.area
    expected = max(total, 0.0)
    assert abs(s.area - expected) <= max(1e-12 * expected, 1e-15), (
        f"area {s.area!r} vs its loops' {expected!r}"
    )
    assert s.empty == (not s.loops)
    assert s.n_components == sum(not lp.hole for lp in s.loops)
    assert s.n_holes == sum(lp.hole for lp in s.loops)


def check_bound_arcs(s):
    """'bound' arcs lie on an edge of the bounds box; ``touches_bounds`` iff there is one."""
    xmin, xmax, ymin, ymax = s.bounds
    scale = max(xmax - xmin, ymax - ymin)
    n_bound = 0
    for lp in s.loops:
        for arc in lp.arcs:
            if arc.kind != "bound":
                continue
            n_bound += 1
            p = arc.points
            d = np.min(
                np.abs(
                    np.column_stack(
                        [p[:, 0] - xmin, p[:, 0] - xmax, p[:, 1] - ymin, p[:, 1] - ymax]
                    )
                ),
                axis=1,
            )
            assert d.max() <= 1e-9 * scale, f"bound arc off the bounds box by {d.max():.3g} m"
    assert s.touches_bounds == (n_bound > 0)


def assert_row_area(s, robot, z, R, bounds=None, rel=1e-9, **kw):
    """The traced area agrees with :func:`~cdpr_design.testing.reference.row_area`, which must
    converge.

    Agreement within 3 times the reference's error bound or ``rel`` of the area, whichever
    is larger; ``kw`` go to ``row_area``.  Returns the reference area [m^2] and its error bound.
    """
    hints, breaks = slice_hints(s)
    if np.ndim(R) == 3:  # an orientation-set slice: the vertices and tangency points only
        hints = ()
    breaks = np.concatenate(
        [
            breaks,
            tangency_points(s, robot, z, R, RowFrame(bounds if bounds is not None else s.bounds)),
        ]
    )
    ref, err = row_area(
        robot, z, R, bounds if bounds is not None else s.bounds, hints=hints, breaks=breaks, **kw
    )
    assert err <= 1e-8 * ref + 1e-15, (
        f"the row-wise reference did not converge: {ref!r} +- {err:.3g}"
    )
    tol = max(3 * err, rel * max(ref, s.area), 1e-15)
    assert abs(s.area - ref) <= tol, (
        f"traced {s.area!r} vs row-wise {ref!r} (error bound {err:.3g})"
    )
    return ref, err


def assert_grid(s, robot, z, R, n=200, zoom=False):
    """Traced area inside the corner-classification bracket of an n x n grid over the
    bounds, or (``zoom``, for tiny cross-sections) over the loops' box grown by half."""
    bounds = s.bounds
    if zoom and s.loops:
        p = np.concatenate([lp.points for lp in s.loops])
        lo, hi = p.min(axis=0), p.max(axis=0)
        pad = 0.5 * (hi - lo)
        bounds = (
            max(bounds[0], lo[0] - pad[0]),
            min(bounds[1], hi[0] + pad[0]),
            max(bounds[2], lo[1] - pad[1]),
            min(bounds[3], hi[1] + pad[1]),
        )
    lo, hi = grid_bracket(robot, z, R, bounds, n)
    assert lo - 1e-9 <= s.area <= hi + 1e-9, (
        f"traced {s.area!r} outside the grid bracket [{lo!r}, {hi!r}]"
    )


def validate(s, robot, z, R, grid=300, zoom=False):
    """Everything checkable on one traced slice, against the independent references.

    Returns
    -------
    (float, float)
        The row-wise reference area [m^2] and its error bound (:func:`assert_row_area`).
    """
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    check_sides(s, robot, z, R)
    assert_grid(s, robot, z, R, n=grid, zoom=zoom)
    return assert_row_area(s, robot, z, R)
