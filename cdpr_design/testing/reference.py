"""Reference computations that share no code with the tracer or the evaluator.

Accuracy claims are checked against computations built from the point tests of
:mod:`cdpr_design.closure` and numpy alone (no curve, arrangement or quadrature of the
tracer), so that an error in the method cannot hide in its own reference:

* :func:`row_area`: row-wise bisection.  Rows along a generic direction (so that no flat
  side of a cross-section is parallel to them); on each row the inside intervals are
  found by sampling and every in/out transition is bisected to 1e-12 of the frame scale
  with the point test, giving the exact row length L(v); the area is the adaptive
  Gauss-Kronrod (7, 15) quadrature of L(v), with error bound ``sum |K15 - G7|`` plus the
  bisection tolerance.  The traced vertices and tangency points, and the traced arcs,
  are used only as *hints* (panel edges, extra sample points): every sample is
  classified by the point test.

  Why not the midpoint rule at N and 2N rows with Richardson extrapolation: L(v) has
  kinks (at every vertex) and square-root points (where a boundary arc is tangent to
  the rows), so the midpoint error is not c h^2 and ``|A_2N - A_N| / 3`` under-estimates
  the error of the extrapolated value.  And a reference without the hints misses the
  thin slivers next to near-tangent rows, while its own error estimate does not see
  them.  With the hints the result does not depend on the row direction.
* :func:`grid_bracket`: classification of the corners of a fine grid; cells whose four
  corners are inside give a lower bound, cells with mixed corners the error bar.
  :func:`reference_area` is the same idea on cell centres, with an error bound from the
  cells next to a change of class; :func:`grid_area` is the plain midpoint grid (the
  baseline the benchmarks time).
* :func:`determinant`: the 6 x 6 determinants of the unnormalised columns
  ``[l_i ; (R b_i) x l_i]``, evaluated directly (not from the tracer's coefficients),
  in floating point and, where the first-order distance |f| / |grad f| is 0 / 0
  (double components, nodes), in exact rational arithmetic
  (:func:`exact_determinant`, :func:`exact_distance_along`, :func:`exact_inside`).
* :func:`segment_distance`: the distance between two segments from end-point distances
  and the lines' interior closest points, for the cable-cable interference sets.

The references bisect with the "nullspace" test at ``REF_TOL``, far below its default
tolerance (the default moves the decided boundary by about 1e-9 of the frame scale, and
by much more next to corners where the margin vanishes to second order), and every
bracket :func:`row_lengths` finds is cross-checked with Theorem 1 ("hyperplane",
independent code).
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np

import cdpr_design.closure
import cdpr_design.section
from cdpr_design.closure import wrench_closure

__all__ = [
    "REF_TOL",
    "ROW_ANGLE",
    "inside",
    "bisect",
    "KRONROD_X",
    "KRONROD_W",
    "GAUSS_W",
    "RowFrame",
    "row_lengths",
    "row_area",
    "tangency_points",
    "slice_hints",
    "grid_classification",
    "grid_bracket",
    "reference_area",
    "grid_area",
    "determinant",
    "curve_distance",
    "frame_scale",
    "exact_determinant",
    "exact_distance_along",
    "exact_inside",
    "segment_distance",
    "cable_gap",
]

#: Decision tolerance of the reference point tests (dimensionless sine/cosine).
REF_TOL = 1e-13
#: Row direction of the row-wise reference [rad]: generic, none of the tracer's angles.
ROW_ANGLE = 0.3719


def inside(robot, xy, z, R, bounds=None, method="nullspace", tol=REF_TOL):
    """Point test on plane points (n, 2), restricted to ``bounds`` when given; for a stack
    of rotations R (n, 3, 3), inside at all of them (the orientation-set workspace)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    out = np.zeros(len(xy), dtype=bool)
    ok = np.ones(len(xy), dtype=bool)
    if bounds is not None:
        xmin, xmax, ymin, ymax = bounds
        ok = (xy[:, 0] >= xmin) & (xy[:, 0] <= xmax) & (xy[:, 1] >= ymin) & (xy[:, 1] <= ymax)
    if ok.any():
        p = np.column_stack([xy[ok], np.full(ok.sum(), float(z))])
        Rs = (
            [R] if R is None or np.ndim(R) == 2 else list(R)
        )  # a stack: inside at every orientation
        out[ok] = np.all(
            [wrench_closure(robot, p, Rj, method=method, tol=tol) for Rj in Rs], axis=0
        )
    return out


def bisect(robot, z, R, bounds, p_in, p_out, eps):
    """Bisect segments [p_in, p_out] (inside, outside) until shorter than ``eps``."""
    p_in, p_out = p_in.copy(), p_out.copy()
    length = np.linalg.norm(p_out - p_in, axis=1).max(initial=0.0)
    steps = max(0, math.ceil(math.log2(max(length, eps) / eps)))
    for _ in range(steps):
        mid = 0.5 * (p_in + p_out)
        ins = inside(robot, mid, z, R, bounds)
        p_in[ins], p_out[~ins] = mid[ins], mid[~ins]
    return p_in, p_out


# Gauss-Kronrod (7, 15) on [-1, 1] (QUADPACK qk15; checked in test_reference_quadrature)
_XGK = np.array(
    [
        0.991455371120812639206854697526329,
        0.949107912342758524526189684047851,
        0.864864423359769072789712788640926,
        0.741531185599394439863864773280788,
        0.586087235467691130294144845693013,
        0.405845151377397166906606412076961,
        0.207784955007898467600689403773245,
        0.0,
    ]
)
_WGK = np.array(
    [
        0.022935322010529224963732008058970,
        0.063092092629978553290700663189204,
        0.104790010322250183839876322541518,
        0.140653259715525918745189590510238,
        0.169004726639267902826583426598550,
        0.190350578064785409913256402421014,
        0.204432940075298892414161999234649,
        0.209482141084727828012999174891714,
    ]
)
KRONROD_X = np.concatenate([-_XGK[:-1], _XGK[::-1]])  # 15 nodes, increasing
KRONROD_W = np.concatenate([_WGK[:-1], _WGK[::-1]])
GAUSS_W = np.zeros(15)
GAUSS_W[1::2] = np.polynomial.legendre.leggauss(7)[1]  # the 7 Gauss nodes are the odd Kronrod ones


class RowFrame:
    """Rows ``v = const`` along the generic direction ``ROW_ANGLE``, covering ``bounds``."""

    def __init__(self, bounds):
        xmin, xmax, ymin, ymax = bounds
        self.bounds = bounds
        self.centre = np.array([(xmin + xmax) / 2, (ymin + ymax) / 2])
        self.half = 0.5 * math.hypot(xmax - xmin, ymax - ymin) * 1.0001
        self.scale = max(xmax - xmin, ymax - ymin)
        self.eu = np.array([math.cos(ROW_ANGLE), math.sin(ROW_ANGLE)])
        self.ev = np.array([-self.eu[1], self.eu[0]])

    def uv(self, xy):
        d = np.asarray(xy) - self.centre
        return d @ self.eu, d @ self.ev

    def xy(self, u, v):
        return (
            self.centre + np.asarray(u)[..., None] * self.eu + np.asarray(v)[..., None] * self.ev
        )


def _crossings(frame, arcs, v, robot, z, R):
    """u of the crossings of traced arcs with the rows ``v``, moved onto their exact curves.

    ``arcs`` are (points (k, 2) world, 6-set or None) pairs, open polylines.  The chord
    crossing is refined by Newton's method on the arc's determinant (evaluated here,
    :func:`determinant`) along the row: densified chords are up to ~1e-4 of the scale
    off curved arcs, more than the width of thin horns near their tips.
    """
    out = [[] for _ in v]
    h = 1e-7 * frame.scale
    for pts, S in arcs:
        uv = np.column_stack(frame.uv(pts))
        a, b = uv[:-1], uv[1:]
        lo, hi = np.minimum(a[:, 1], b[:, 1]), np.maximum(a[:, 1], b[:, 1])
        rows, us = [], []
        for r, vr in enumerate(v):
            k = np.flatnonzero((lo <= vr) & (vr < hi))
            if len(k):
                t = (vr - a[k, 1]) / (b[k, 1] - a[k, 1])
                rows += [r] * len(k)
                us.append(a[k, 0] + t * (b[k, 0] - a[k, 0]))
        if not rows:
            continue
        rows, u0 = np.array(rows), np.concatenate(us)
        u = u0.copy()
        if S is not None:
            vv = v[rows]
            for _ in range(8):
                f0 = determinant(robot, R, S, frame.xy(u, vv), z)
                df = (
                    determinant(robot, R, S, frame.xy(u + h, vv), z)
                    - determinant(robot, R, S, frame.xy(u - h, vv), z)
                ) / (2 * h)
                step = np.where(df != 0, f0 / np.where(df != 0, df, 1.0), 0.0)
                u = u - np.clip(step, -1e-3 * frame.scale, 1e-3 * frame.scale)
            u = np.where(
                np.abs(u - u0) < 1e-3 * frame.scale, u, u0
            )  # Newton went elsewhere: keep the chord
        for r, x in zip(rows, u):
            out[r].append(x)
    return out


def row_lengths(
    robot, z, R, frame, v, n_samples=128, hints=(), check=24, special=(), counts=False
):
    """Exact (bisected) length of the inside part of each row ``v`` [m].

    Each row is sampled at ``n_samples`` uniform points, at the abscissae of the
    ``special`` points (world: traced vertices and tangency points, next to which the
    thinnest slivers are) and, when ``hints`` (traced arcs: (points, 6-set) pairs) are
    given, just beside and between their crossings with the row.  Hints only tell the
    sampler where thin intervals may be: every sample is classified by the point test.
    Each in/out transition between consecutive samples is bisected to 1e-12 of the
    frame scale.  With ``counts``, also returns the number of transitions per row.
    """
    v = np.asarray(v, dtype=float)
    u = np.linspace(-frame.half, frame.half, n_samples)
    if len(special):
        su, _ = frame.uv(np.asarray(special).reshape(-1, 2))
        u = np.union1d(u, su[np.abs(su) < frame.half])
        n_samples = len(u)
    extra = [[] for _ in v]
    if hints:
        eps = 1e-9 * frame.scale
        for r, c in enumerate(_crossings(frame, hints, v, robot, z, R)):
            c = np.sort(np.asarray(c))
            if len(c):
                mids = 0.5 * (c[1:] + c[:-1])
                extra[r] = np.concatenate([c - eps, c + eps, mids])
    width = max((len(e) for e in extra), default=0)
    U = np.empty((len(v), n_samples + width))
    U[:, :n_samples] = u
    U[:, n_samples:] = u[-1]  # padding: duplicates of an outside sample
    for r, e in enumerate(extra):
        U[r, n_samples : n_samples + len(e)] = np.clip(e, -frame.half, frame.half)
    U.sort(axis=1)
    pts = frame.xy(U, v[:, None])
    ins = inside(robot, pts.reshape(-1, 2), z, R, frame.bounds).reshape(U.shape)
    assert not ins[:, [0, -1]].any(), "row ends must be outside"
    r, j = np.nonzero(ins[:, 1:] != ins[:, :-1])
    entering = ~ins[r, j]  # out -> in along +u
    a, b = pts[r, j], pts[r, j + 1]
    p_in = np.where(entering[:, None], b, a)
    p_out = np.where(entering[:, None], a, b)
    p_in, p_out = bisect(robot, z, R, frame.bounds, p_in, p_out, 1e-12 * frame.scale)
    ut, _ = frame.uv(0.5 * (p_in + p_out))
    if check and len(p_in):
        # independent confirmation of the brackets with Theorem 1, 1e-7 of the scale
        # either side of the transition (the decided boundaries of both tests at
        # REF_TOL are much closer than that), or less where the next transition on the
        # row is nearer (rows through a corner)
        order = np.lexsort((ut, r))
        gap = np.full(len(ut), np.inf)
        same = r[order][1:] == r[order][:-1]
        dif = np.where(same, np.diff(ut[order]), np.inf)
        gap[order[1:]] = np.minimum(gap[order[1:]], dif)
        gap[order[:-1]] = np.minimum(gap[order[:-1]], dif)
        offset = np.minimum(1e-7 * frame.scale, 0.25 * gap)
        ok = np.flatnonzero(offset > 1e-11 * frame.scale)
        pick = (
            ok[np.unique(np.linspace(0, len(ok) - 1, min(len(ok), check)).astype(int))]
            if len(ok)
            else ok
        )
        d = np.where(entering[pick, None], frame.eu, -frame.eu)  # towards the inside
        t = 0.5 * (p_in + p_out)[pick]
        o = offset[pick, None]
        hin = inside(robot, t + o * d, z, R, frame.bounds, method="hyperplane")
        hout = inside(robot, t - o * d, z, R, frame.bounds, method="hyperplane")
        bad = np.flatnonzero(~hin | hout)
        assert not len(bad), f"Theorem 1 disagrees with bisected brackets at {t[bad[:3]].tolist()}"
    lengths = np.zeros(len(v))
    np.add.at(lengths, r, np.where(entering, -ut, ut))
    if counts:
        return lengths, np.bincount(r, minlength=len(v))
    return lengths


def row_area(
    robot,
    z,
    R=None,
    bounds=None,
    *,
    hints=(),
    breaks=(),
    rtol=1e-11,
    n_panels=16,
    max_rounds=40,
    n_samples=128,
    max_panels=4000,
):
    """Area [m^2] by adaptive Gauss-Kronrod (7, 15) quadrature of the row lengths, and its error
    bound.

    The integrand L(v) (exact row lengths, :func:`row_lengths`) is smooth between the
    heights of the cross-section's corners and tangencies, where it has kinks and
    square-root ends: panels are split in halves until ``|K15 - G7|`` (the error
    estimate of the pair, which sees kinks and jumps) is below their share of
    ``rtol`` times the area.  ``breaks`` (world points: the traced vertices and the
    points where traced arcs are tangent to the rows) place initial panel edges, which
    makes the convergence fast where they are right, and are sampled on every row.

    Adaptive quadrature cannot see a feature narrower than its node spacing, and a
    sampled row cannot see an interval shorter than its sample spacing: the thinnest
    slivers of the cross-section are next to the vertices and to the tangency points,
    which is why those are sampled on every row.
    """
    if bounds is None:
        bounds = cdpr_design.section.default_bounds(robot, R)
    frame = RowFrame(bounds)
    xmin, xmax, ymin, ymax = bounds
    corners = np.array(
        [[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]]
    )  # vertices of any clipped slice
    breaks = np.concatenate([np.asarray(breaks, dtype=float).reshape(-1, 2), corners])
    edges = np.linspace(-frame.half, frame.half, n_panels + 1)
    if len(breaks):
        _, vb = frame.uv(np.asarray(breaks).reshape(-1, 2))
        edges = np.union1d(edges, vb[(vb > -frame.half) & (vb < frame.half)])
        edges = edges[np.concatenate([[True], np.diff(edges) > 1e-9 * frame.scale])]
    panels = np.column_stack([edges[:-1], edges[1:]])
    total, error, scale_area = 0.0, 0.0, None
    for _ in range(max_rounds):
        mid, hw = panels.mean(axis=1), 0.5 * (panels[:, 1] - panels[:, 0])
        v = (mid[:, None] + hw[:, None] * KRONROD_X).ravel()
        L, n = row_lengths(robot, z, R, frame, v, n_samples, hints, special=breaks, counts=True)
        L, n = L.reshape(-1, 15), n.reshape(-1, 15)
        k15, g7 = hw * (L @ KRONROD_W), hw * (L @ GAUSS_W)
        # quadrature error estimate, plus the bisection tolerance of every transition
        err = np.abs(k15 - g7) + 2 * hw * n.max(axis=1) * 1e-12 * frame.scale
        if scale_area is None:
            scale_area = max(float(k15.sum()), 1e-300)
        share = (
            rtol * scale_area * (2 * hw) / (2 * frame.half)
            + 2 * hw * n.max(axis=1) * 1e-12 * frame.scale
        )
        done = (err <= share) | (hw < 1e-9 * frame.scale)
        total += float(k15[done].sum())
        error += float(err[done].sum())
        rest = panels[~done]
        if not len(rest):
            break
        if 2 * len(rest) > max_panels:  # not converging: report what is left as error
            total += float(k15[~done].sum())
            error += float(err[~done].sum())
            break
        m = rest.mean(axis=1)
        panels = np.concatenate(
            [np.column_stack([rest[:, 0], m]), np.column_stack([m, rest[:, 1]])]
        )
    else:
        error += float(err[~done].sum())
        total += float(k15[~done].sum())
    return total, error


def tangency_points(s, robot, z, R, frame):
    """Points where traced arcs are tangent to the rows (f = 0, df/du = 0), refined by Newton."""
    out = []
    h = 1e-5 * frame.scale
    eu, ev = frame.eu, frame.ev
    for lp in s.loops:
        for arc in lp.arcs:
            if arc.kind == "bound" or len(arc.points) < 3:
                continue
            _, v = frame.uv(arc.points)
            dv = np.diff(v)
            idx = np.flatnonzero(dv[:-1] * dv[1:] <= 0) + 1
            S = arc.combination
            Ra = R[arc.orientations[0]] if np.ndim(R) == 3 else R  # an orientation-set slice's arc
            for i in idx:
                p = arc.points[i].copy()
                for _ in range(12):

                    def f(q):
                        return determinant(robot, Ra, S, np.atleast_2d(q), z)[0]

                    fu = (f(p + h * eu) - f(p - h * eu)) / (2 * h)
                    fv = (f(p + h * ev) - f(p - h * ev)) / (2 * h)
                    fuu = (f(p + h * eu) - 2 * f(p) + f(p - h * eu)) / h**2
                    fuv = (
                        f(p + h * (eu + ev))
                        - f(p + h * (eu - ev))
                        - f(p - h * (eu - ev))
                        + f(p - h * (eu + ev))
                    ) / (4 * h**2)
                    J = np.array([[fu, fv], [fuu, fuv]])
                    try:
                        du, dvv = np.linalg.solve(J, [f(p), fu])
                    except np.linalg.LinAlgError:
                        break
                    p = p - du * eu - dvv * ev
                    if math.hypot(du, dvv) < 1e-14 * frame.scale:
                        break
                out.append(
                    p if np.linalg.norm(p - arc.points[i]) < 1e-2 * frame.scale else arc.points[i]
                )
    return np.array(out).reshape(-1, 2)


def slice_hints(s):
    """Traced arcs (as sampler hints) and vertices (as panel edges) of a slice."""
    hints = [
        (a.points, a.combination if a.kind != "bound" else None) for lp in s.loops for a in lp.arcs
    ]
    breaks = [a.points[[0, -1]] for lp in s.loops for a in lp.arcs]
    return hints, (np.concatenate(breaks) if breaks else np.zeros((0, 2)))


def grid_classification(robot, z, R, bounds, n):
    """Corner classification of an n x n cell grid over ``bounds``: (n+1, n+1) bool, cell area."""
    xmin, xmax, ymin, ymax = bounds
    x = np.linspace(xmin, xmax, n + 1)
    y = np.linspace(ymin, ymax, n + 1)
    X, Y = np.meshgrid(x, y, indexing="xy")
    ins = inside(
        robot, np.column_stack([X.ravel(), Y.ravel()]), z, R, tol=cdpr_design.closure.DEFAULT_TOL
    )
    return ins.reshape(n + 1, n + 1), (x[1] - x[0]) * (y[1] - y[0])


def grid_bracket(robot, z, R, bounds, n=200):
    """(lower, upper) area bounds from the corners of an n x n grid [m^2]."""
    c, cell = grid_classification(robot, z, R, bounds, n)
    k = c[:-1, :-1].astype(int) + c[1:, :-1] + c[:-1, 1:] + c[1:, 1:]
    full, mixed = np.count_nonzero(k == 4), np.count_nonzero((k > 0) & (k < 4))
    return full * cell, (full + mixed) * cell


def determinant(robot, R, S, xy, z):
    """det of the 6 columns [l_i ; (R b_i) x l_i], i in S (1-based), at plane points (n, 2)."""
    idx = np.asarray(S) - 1
    R = np.eye(3) if R is None else np.asarray(R)
    rb = robot.platform[idx] @ R.T  # (6, 3)
    p = np.column_stack([xy, np.full(len(xy), float(z))])  # (n, 3)
    cable = robot.base[idx][None] - p[:, None, :] - rb[None]  # (n, 6, 3)
    mom = np.cross(rb[None], cable)
    M = np.concatenate([cable, mom], axis=2)  # (n, 6 cols, 6 rows)
    return np.linalg.det(np.swapaxes(M, 1, 2))


def curve_distance(robot, R, S, xy, z, h):
    """First-order distance |f| / |grad f| of plane points to the curve f_S = 0 [m]."""
    f = determinant(robot, R, S, xy, z)
    ex, ey = np.array([h, 0.0]), np.array([0.0, h])
    fx = (determinant(robot, R, S, xy + ex, z) - determinant(robot, R, S, xy - ex, z)) / (2 * h)
    fy = (determinant(robot, R, S, xy + ey, z) - determinant(robot, R, S, xy - ey, z)) / (2 * h)
    g = np.hypot(fx, fy)
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.where(g > 0, np.abs(f) / g, np.where(f == 0, 0.0, np.inf))
    return d, f, g


def frame_scale(robot):
    return (
        float(np.max(robot.frame_size)) if np.max(robot.frame_size) > 0 else 2 * robot.length_scale
    )


def _exact_det(M):
    """Exact determinant of a square matrix of Fractions (Gaussian elimination)."""
    M = [row[:] for row in M]
    n, det = len(M), Fraction(1)
    for k in range(n):
        piv = next((i for i in range(k, n) if M[i][k] != 0), None)
        if piv is None:
            return Fraction(0)
        if piv != k:
            M[k], M[piv] = M[piv], M[k]
            det = -det
        det *= M[k][k]
        for i in range(k + 1, n):
            if M[i][k] != 0:
                r = M[i][k] / M[k][k]
                M[i] = [a - r * b for a, b in zip(M[i], M[k])]
    return det


def exact_determinant(robot, R, S, point, z):
    """f_S at one plane point in exact rational arithmetic (from the float64 data)."""
    idx = np.asarray(S) - 1
    R = np.eye(3) if R is None else np.asarray(R)
    rb = robot.platform[idx] @ R.T
    p = [Fraction(float(point[0])), Fraction(float(point[1])), Fraction(float(z))]
    cols = []
    for i, k in enumerate(idx):
        b = [Fraction(float(v)) for v in rb[i]]
        c = [Fraction(float(robot.base[k][j])) - p[j] - b[j] for j in range(3)]
        m = [b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]]
        cols.append(c + m)
    return _exact_det([list(r) for r in zip(*cols)])


def exact_distance_along(robot, R, S, point, normal, z, h):
    """Upper bound on the distance from ``point`` to a zero of f_S on the line along ``normal``.

    f_S restricted to the line ``point + t normal`` (|normal| = 1) is a cubic
    ``a0 + a1 t + a2 t^2 + a3 t^3``; its coefficients are interpolated exactly (rational
    arithmetic) from four exact values.  The smallest root modulus is at most
    ``(C(3, k) |a0 / a_k|)^(1/k)`` for every k (the k smallest roots' product is at most
    C(3, k) |a0 / a_k|), a rigorous bound that also holds on double components and at
    singular points, where the first-order estimate |f| / |grad f| is 0 / 0 in floating
    point.  (A complex pair counts: its modulus bounds how far the point is from where
    f_S vanishes to second order.)
    """
    ts = [Fraction(k) * Fraction(h) for k in (-1, 0, 1, 2)]
    n = [Fraction(float(normal[0])), Fraction(float(normal[1]))]
    x0, y0 = Fraction(float(point[0])), Fraction(float(point[1]))
    vals = [exact_determinant(robot, R, S, (x0 + t * n[0], y0 + t * n[1]), z) for t in ts]
    if vals[1] == 0:
        return 0.0
    # Newton divided differences, then expansion to monomial coefficients (exact)
    c = list(vals)
    for j in range(1, 4):
        for i in range(3, j - 1, -1):
            c[i] = (c[i] - c[i - 1]) / (ts[i] - ts[i - j])
    coeffs = [Fraction(0)] * 4
    basis = [Fraction(1)]  # increasing powers
    for i in range(4):
        for k, b in enumerate(basis):
            coeffs[k] += c[i] * b
        basis = [Fraction(0)] + basis
        for k in range(len(basis) - 1):
            basis[k] -= ts[i] * basis[k + 1]
    a0 = abs(coeffs[0])
    bounds = [
        (math.comb(3, k) * a0 / abs(coeffs[k])) ** (1.0 / k) if coeffs[k] != 0 else math.inf
        for k in (1, 2, 3)
    ]
    return float(min(bounds)) * math.hypot(float(normal[0]), float(normal[1]))


def exact_inside(robot, xy, z, R=None) -> bool:
    """Theorem 1 with exact rational determinants: every hyperplane through five independent
    columns has a column strictly on each side (and rank W = 6)."""
    m, full_rank = robot.m, False
    for T in itertools.combinations(range(1, m + 1), 5):
        sides = [
            exact_determinant(robot, R, T + (j,), xy, z) for j in range(1, m + 1) if j not in T
        ]
        if any(sides):
            full_rank = True
            if not (any(x > 0 for x in sides) and any(x < 0 for x in sides)):
                return False
    return full_rank


def reference_area(robot, z, R, bounds, n=120, mask=None, tol=REF_TOL) -> tuple[float, float]:
    """Grid area [m^2] of the point test over ``bounds`` and its error bound [m^2].

    The null-space test at ``tol`` (so that margins ~1e-9 next to a face still decide) on
    the centres of an n x n cell grid; the error is bounded by the cells next to a change
    of class (their area, plus 2 cells of slack for features the grid cannot see).  With
    ``mask`` (a box xmin, xmax, ymin, ymax), only the cells whose centres lie inside it
    count.
    """
    xmin, xmax, ymin, ymax = bounds
    hx, hy = (xmax - xmin) / n, (ymax - ymin) / n
    x = xmin + hx * (np.arange(n) + 0.5)
    y = ymin + hy * (np.arange(n) + 0.5)
    X, Y = np.meshgrid(x, y, indexing="ij")
    ins = wrench_closure(
        robot, np.c_[X.ravel(), Y.ravel(), np.full(X.size, z)], R, tol=tol
    ).reshape(n, n)
    if mask is not None:
        ins &= (X >= mask[0]) & (X <= mask[1]) & (Y >= mask[2]) & (Y <= mask[3])
    edge = np.zeros_like(ins)
    dx, dy = ins[1:] != ins[:-1], ins[:, 1:] != ins[:, :-1]
    edge[1:] |= dx
    edge[:-1] |= dx
    edge[:, 1:] |= dy
    edge[:, :-1] |= dy
    return float(ins.sum() * hx * hy), float((edge.sum() + 2) * hx * hy)


def grid_area(robot, z, R, bounds, n) -> float:
    """Area [m^2] of an n x n midpoint grid over ``bounds`` classified by the default point test.

    The grid classification a user would write; no error bound (see :func:`reference_area`).
    """
    xs = np.linspace(bounds[0], bounds[1], n + 1)
    ys = np.linspace(bounds[2], bounds[3], n + 1)
    X, Y = np.meshgrid((xs[:-1] + xs[1:]) / 2, (ys[:-1] + ys[1:]) / 2, indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
    inside = wrench_closure(robot, P, R)
    return inside.mean() * (bounds[1] - bounds[0]) * (bounds[3] - bounds[2])


def _point_segment(x, a, b):
    d = b - a
    t = np.clip(
        np.einsum("...k,...k->...", x - a, d)
        / np.maximum(np.einsum("...k,...k->...", d, d), 1e-300),
        0,
        1,
    )
    return np.linalg.norm(x - (a + t[..., None] * d), axis=-1)


def segment_distance(p0, p1, q0, q1):
    """Distance between segments [p0, p1] and [q0, q1] (stacks (..., 3)).

    The minimum of the four end-point distances and, where both lines' closest points are
    interior, theirs.
    """
    cands = [
        _point_segment(p0, q0, q1),
        _point_segment(p1, q0, q1),
        _point_segment(q0, p0, p1),
        _point_segment(q1, p0, p1),
    ]
    u, v, w = p1 - p0, q1 - q0, p0 - q0
    a, b, c = (np.einsum("...k,...k->...", x, y) for x, y in ((u, u), (u, v), (v, v)))
    d, e = np.einsum("...k,...k->...", u, w), np.einsum("...k,...k->...", v, w)
    den = a * c - b * b
    with np.errstate(divide="ignore", invalid="ignore"):
        s, t = (b * e - c * d) / den, (a * e - b * d) / den
    ok = (den > 1e-14 * a * c) & (s >= 0) & (s <= 1) & (t >= 0) & (t <= 1)
    gap = np.linalg.norm(
        w + np.nan_to_num(s)[..., None] * u - np.nan_to_num(t)[..., None] * v, axis=-1
    )
    cands.append(np.where(ok, gap, np.inf))
    return np.min(cands, axis=0)


def cable_gap(robot, R, i, j, p):
    """Distance [m] between cables i and j (0-based) at positions p (n, 3) and rotation R."""
    p = np.atleast_2d(p)
    Rb = robot.platform @ R.T
    A = robot.base
    return segment_distance(
        np.broadcast_to(A[i], p.shape), p + Rb[i], np.broadcast_to(A[j], p.shape), p + Rb[j]
    )
