"""Validation of the exact cross-section tracer (GUIDE §4, §6) against computations
that share no code with it.

References implemented here, from the point tests and numpy only:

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
  the rows), so the midpoint error is not c h^2; measured on the library robots,
  ``|A_2N - A_N| / 3`` under-estimated the true error of the extrapolated value by
  factors up to 30 (N = 256).  And a reference without the hints misses the thin
  slivers next to near-tangent rows (IPAnema 1 IROS at identity: 1.6e-6 m^2, a relative
  1e-7, while its own error estimate said 3e-11).  With the hints the result does not
  depend on the row direction to 3e-12 relative (four directions tried).
* :func:`grid_bracket`: classification of the corners of a fine grid; cells whose four
  corners are inside give a lower bound, cells with mixed corners the error bar.
* closed forms: rectangles (IPAnema 2 / WDPSS / MACARM at identity), edges found by
  bisection along the two axes through the centre with Theorem 1.
* :func:`determinant`: the 6 x 6 determinants of the unnormalised columns
  ``[l_i ; (R b_i) x l_i]``, evaluated directly (not from the tracer's coefficients),
  in floating point and, where the first-order distance |f| / |grad f| is 0 / 0
  (double components, nodes), in exact rational arithmetic.

The tracer classifies with the "nullspace" test at its default tolerance; the
references bisect with it at ``REF_TOL``, far below the default (the default tolerance
moves the decided boundary by about 1e-9 of the frame scale, and by much more next to
corners where the margin vanishes to second order), and every bracket they find is
cross-checked with Theorem 1 ("hyperplane", independent code).

The two-component and hole cases were found by a seeded offline search over library
and perturbed robots, orientations and heights (tracer reports >= 2 outer loops or a
hole), and are confirmed here by connected-component labelling of a grid
classification.  The same search found the tracer bugs of the last section.
"""

from __future__ import annotations

import math
import itertools
from fractions import Fraction

import numpy as np
import pytest
from scipy import ndimage

import cdpr_design
from cdpr_design import Robot, library, rpy, wrench_closure
from cdpr_design.errors import InputError
from cdpr_design.section import trace_slice

#: Decision tolerance of the reference point tests (dimensionless sine/cosine).
REF_TOL = 1e-13
#: Row direction of the row-wise reference [rad]: generic, none of the tracer's angles.
ROW_ANGLE = 0.3719
TILT = (5.0, -7.0, 12.0)


# ----------------------------------------------------------------------------------
# references
# ----------------------------------------------------------------------------------
def _inside(robot, xy, z, R, bounds=None, method="nullspace", tol=REF_TOL):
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
        Rs = [R] if R is None or np.ndim(R) == 2 else list(R)  # a stack: inside at every orientation
        out[ok] = np.all([wrench_closure(robot, p, Rj, method=method, tol=tol) for Rj in Rs], axis=0)
    return out


def _bisect(robot, z, R, bounds, p_in, p_out, eps):
    """Bisect segments [p_in, p_out] (inside, outside) until shorter than ``eps``."""
    p_in, p_out = p_in.copy(), p_out.copy()
    length = np.linalg.norm(p_out - p_in, axis=1).max(initial=0.0)
    steps = max(0, math.ceil(math.log2(max(length, eps) / eps)))
    for _ in range(steps):
        mid = 0.5 * (p_in + p_out)
        ins = _inside(robot, mid, z, R, bounds)
        p_in[ins], p_out[~ins] = mid[ins], mid[~ins]
    return p_in, p_out


# Gauss-Kronrod (7, 15) on [-1, 1] (QUADPACK qk15; checked in test_reference_quadrature)
_XGK = np.array([0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                 0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                 0.207784955007898467600689403773245, 0.0])
_WGK = np.array([0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                 0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                 0.204432940075298892414161999234649, 0.209482141084727828012999174891714])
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
        return self.centre + np.asarray(u)[..., None] * self.eu + np.asarray(v)[..., None] * self.ev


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
                df = (determinant(robot, R, S, frame.xy(u + h, vv), z) - determinant(robot, R, S, frame.xy(u - h, vv), z)) / (2 * h)
                step = np.where(df != 0, f0 / np.where(df != 0, df, 1.0), 0.0)
                u = u - np.clip(step, -1e-3 * frame.scale, 1e-3 * frame.scale)
            u = np.where(np.abs(u - u0) < 1e-3 * frame.scale, u, u0)  # Newton went elsewhere: keep the chord
        for r, x in zip(rows, u):
            out[r].append(x)
    return out


def row_lengths(robot, z, R, frame, v, n_samples=128, hints=(), check=24, special=(), counts=False):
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
        U[r, n_samples:n_samples + len(e)] = np.clip(e, -frame.half, frame.half)
    U.sort(axis=1)
    pts = frame.xy(U, v[:, None])
    ins = _inside(robot, pts.reshape(-1, 2), z, R, frame.bounds).reshape(U.shape)
    assert not ins[:, [0, -1]].any(), "row ends must be outside"
    r, j = np.nonzero(ins[:, 1:] != ins[:, :-1])
    entering = ~ins[r, j]  # out -> in along +u
    a, b = pts[r, j], pts[r, j + 1]
    p_in = np.where(entering[:, None], b, a)
    p_out = np.where(entering[:, None], a, b)
    p_in, p_out = _bisect(robot, z, R, frame.bounds, p_in, p_out, 1e-12 * frame.scale)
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
        pick = ok[np.unique(np.linspace(0, len(ok) - 1, min(len(ok), check)).astype(int))] if len(ok) else ok
        d = np.where(entering[pick, None], frame.eu, -frame.eu)  # towards the inside
        t = 0.5 * (p_in + p_out)[pick]
        o = offset[pick, None]
        hin = _inside(robot, t + o * d, z, R, frame.bounds, method="hyperplane")
        hout = _inside(robot, t - o * d, z, R, frame.bounds, method="hyperplane")
        bad = np.flatnonzero(~hin | hout)
        assert not len(bad), f"Theorem 1 disagrees with bisected brackets at {t[bad[:3]].tolist()}"
    lengths = np.zeros(len(v))
    np.add.at(lengths, r, np.where(entering, -ut, ut))
    if counts:
        return lengths, np.bincount(r, minlength=len(v))
    return lengths


def row_area(robot, z, R=None, bounds=None, *, hints=(), breaks=(), rtol=1e-11, n_panels=16, max_rounds=40,
             n_samples=128, max_panels=4000):
    """Area [m^2] by adaptive Gauss-Kronrod (7, 15) quadrature of the row lengths, and its error bound.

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
    corners = np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]])  # vertices of any clipped slice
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
        share = rtol * scale_area * (2 * hw) / (2 * frame.half) + 2 * hw * n.max(axis=1) * 1e-12 * frame.scale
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
        panels = np.concatenate([np.column_stack([rest[:, 0], m]), np.column_stack([m, rest[:, 1]])])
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
                    fuv = (f(p + h * (eu + ev)) - f(p + h * (eu - ev)) - f(p - h * (eu - ev)) + f(p - h * (eu + ev))) / (4 * h**2)
                    J = np.array([[fu, fv], [fuu, fuv]])
                    try:
                        du, dvv = np.linalg.solve(J, [f(p), fu])
                    except np.linalg.LinAlgError:
                        break
                    p = p - du * eu - dvv * ev
                    if math.hypot(du, dvv) < 1e-14 * frame.scale:
                        break
                out.append(p if np.linalg.norm(p - arc.points[i]) < 1e-2 * frame.scale else arc.points[i])
    return np.array(out).reshape(-1, 2)


def slice_hints(s):
    """Traced arcs (as sampler hints) and vertices (as panel edges) of a slice."""
    hints = [(a.points, a.combination if a.kind != "bound" else None) for lp in s.loops for a in lp.arcs]
    breaks = [a.points[[0, -1]] for lp in s.loops for a in lp.arcs]
    return hints, (np.concatenate(breaks) if breaks else np.zeros((0, 2)))


def assert_row_area(s, robot, z, R, bounds=None, rel=1e-9, **kw):
    hints, breaks = slice_hints(s)
    if np.ndim(R) == 3:  # an orientation-set slice: the vertices and tangency points only
        hints = ()
    breaks = np.concatenate([breaks, tangency_points(s, robot, z, R, RowFrame(bounds if bounds is not None else s.bounds))])
    ref, err = row_area(robot, z, R, bounds if bounds is not None else s.bounds, hints=hints, breaks=breaks, **kw)
    assert err <= 1e-8 * ref + 1e-15, f"the row-wise reference did not converge: {ref!r} +- {err:.3g}"
    tol = max(3 * err, rel * max(ref, s.area), 1e-15)
    assert abs(s.area - ref) <= tol, f"traced {s.area!r} vs row-wise {ref!r} (error bound {err:.3g})"
    return ref, err


def grid_classification(robot, z, R, bounds, n):
    """Corner classification of an n x n cell grid over ``bounds``: (n+1, n+1) bool, cell area."""
    xmin, xmax, ymin, ymax = bounds
    x = np.linspace(xmin, xmax, n + 1)
    y = np.linspace(ymin, ymax, n + 1)
    X, Y = np.meshgrid(x, y, indexing="xy")
    ins = _inside(robot, np.column_stack([X.ravel(), Y.ravel()]), z, R, tol=cdpr_design.closure.DEFAULT_TOL)
    return ins.reshape(n + 1, n + 1), (x[1] - x[0]) * (y[1] - y[0])


def grid_bracket(robot, z, R, bounds, n=200):
    """(lower, upper) area bounds from the corners of an n x n grid [m^2]."""
    c, cell = grid_classification(robot, z, R, bounds, n)
    k = c[:-1, :-1].astype(int) + c[1:, :-1] + c[:-1, 1:] + c[1:, 1:]
    full, mixed = np.count_nonzero(k == 4), np.count_nonzero((k > 0) & (k < 4))
    return full * cell, (full + mixed) * cell


def assert_grid(s, robot, z, R, n=200, zoom=False):
    """Traced area inside the corner-classification bracket of an n x n grid over the
    bounds, or (``zoom``, for tiny cross-sections) over the loops' box grown by half."""
    bounds = s.bounds
    if zoom and s.loops:
        p = np.concatenate([lp.points for lp in s.loops])
        lo, hi = p.min(axis=0), p.max(axis=0)
        pad = 0.5 * (hi - lo)
        bounds = (max(bounds[0], lo[0] - pad[0]), min(bounds[1], hi[0] + pad[0]),
                  max(bounds[2], lo[1] - pad[1]), min(bounds[3], hi[1] + pad[1]))
    lo, hi = grid_bracket(robot, z, R, bounds, n)
    assert lo - 1e-9 <= s.area <= hi + 1e-9, f"traced {s.area!r} outside the grid bracket [{lo!r}, {hi!r}]"


def determinant(robot, R, S, xy, z):
    """det of the 6 columns [l_i ; (R b_i) x l_i], i in S (1-based), at plane points (n, 2)."""
    idx = np.asarray(S) - 1
    R = np.eye(3) if R is None else np.asarray(R)
    rb = robot.platform[idx] @ R.T  # (6, 3)
    p = np.column_stack([xy, np.full(len(xy), float(z))])  # (n, 3)
    l = robot.base[idx][None] - p[:, None, :] - rb[None]  # (n, 6, 3)
    mom = np.cross(rb[None], l)
    M = np.concatenate([l, mom], axis=2)  # (n, 6 cols, 6 rows)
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
    return float(np.max(robot.frame_size)) if np.max(robot.frame_size) > 0 else 2 * robot.length_scale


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
        l = [Fraction(float(robot.base[k][j])) - p[j] - b[j] for j in range(3)]
        m = [b[1] * l[2] - b[2] * l[1], b[2] * l[0] - b[0] * l[2], b[0] * l[1] - b[1] * l[0]]
        cols.append(l + m)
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
    bounds = [(math.comb(3, k) * a0 / abs(coeffs[k])) ** (1.0 / k) if coeffs[k] != 0 else math.inf for k in (1, 2, 3)]
    return float(min(bounds)) * math.hypot(float(normal[0]), float(normal[1]))


# ----------------------------------------------------------------------------------
# per-slice checks
# ----------------------------------------------------------------------------------
CURVE_TOL = 1e-9  # [m]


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
            d[i] = exact_distance_along(robot, R, arc.combination, pts[i], (-t[1], t[0]), z, 1e-3 * L)
    return d


def check_curves(s, robot, z, R):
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
    left = _inside(robot, p + delta * n, z, R, s.bounds, method="hyperplane")
    right = _inside(robot, p - delta * n, z, R, s.bounds, method="hyperplane")
    bad = np.flatnonzero(~left | right)
    assert not len(bad), (
        f"{len(bad)}/{len(p)} boundary points without the WCW on exactly their left, e.g. "
        + "; ".join(f"loop {where[i][0]} arc {where[i][1]} point {where[i][2]} {p[i].tolist()}: "
                    f"left={left[i]} right={right[i]}" for i in bad[:3])
    )
    return len(p)


def shoelace(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def check_loops(s):
    assert s.dangling == 0, f"{s.dangling} dangling boundary pieces"
    total = 0.0
    for k, lp in enumerate(s.loops):
        a = shoelace(lp.points)
        if lp.hole:
            assert a < 0 and lp.area < 0, f"hole {k} not clockwise (shoelace {a}, area {lp.area})"
        else:
            assert a > 0 and lp.area > 0, f"outer loop {k} not counter-clockwise (shoelace {a}, area {lp.area})"
        assert abs(a - lp.area) <= 1e-3 * abs(lp.area) + 1e-12, f"loop {k}: polyline area {a} vs exact {lp.area}"
        assert lp.arcs, f"loop {k} has no arcs"
        # the arcs chain the loop: consecutive arcs share their end points
        for j, arc in enumerate(lp.arcs):
            nxt = lp.arcs[(j + 1) % len(lp.arcs)]
            gap = np.linalg.norm(arc.points[-1] - nxt.points[0])
            assert gap <= 1e-9 * max(1.0, float(np.abs(lp.points).max())), f"loop {k}: arcs {j} and {j + 1} do not meet ({gap:.3g} m)"
        total += lp.area
    assert s.area == pytest.approx(max(total, 0.0), rel=1e-12, abs=1e-15)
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
            d = np.min(np.abs(np.column_stack([p[:, 0] - xmin, p[:, 0] - xmax, p[:, 1] - ymin, p[:, 1] - ymax])), axis=1)
            assert d.max() <= 1e-9 * scale, f"bound arc off the bounds box by {d.max():.3g} m"
    assert s.touches_bounds == (n_bound > 0)


# ----------------------------------------------------------------------------------
# robots and cases
# ----------------------------------------------------------------------------------
def mid_height(robot):
    box = robot.frame_box
    return float(box[:, 2].mean())


def perturbed_ipanema2(seed, base_sigma=0.2, platform_sigma=0.02):
    """IPAnema 2 with every anchor and attachment moved (seeded): true cubic curves."""
    rng = np.random.default_rng(seed)
    ip = Robot.named("IPAnema 2")
    return Robot(base=ip.base + rng.normal(0, base_sigma, ip.base.shape),
                 platform=ip.platform + rng.normal(0, platform_sigma, ip.platform.shape),
                 name=f"IPAnema 2 perturbed (seed {seed})")


def robot_12():
    """A 12-cable IPAnema-like box robot: IPAnema 2 plus 4 mid-height cables, crossed."""
    ip = Robot.named("IPAnema 2")
    extra_base = np.array([[-4.0, 3.0, 3.0], [4.0, 3.0, 3.0], [4.0, -3.0, 3.0], [-4.0, -3.0, 3.0]])
    extra_platform = np.array([[0.7, -0.11, 0.5], [-0.7, -0.11, 0.5], [-0.7, 0.11, 0.5], [0.7, 0.11, 0.5]])
    return Robot(base=np.vstack([ip.base, extra_base]), platform=np.vstack([ip.platform, extra_platform]),
                 name="IPAnema-like, 12 cables")


def rotation(tilt):
    return rpy(*TILT) if tilt else None


def _id(name, tilt):
    return f"{name}-{'tilted' if tilt else 'identity'}"


# library robots, m = 7, 8, 9, at mid-height: identity and rpy TILT
LIBRARY = ["IPAnema 1 IROS_CASPR_2016", "COPacabana_Handling", "The Cable Robot Simulator", "Sample IPAnema 3",
           "Example spatial cross_8_cables", "EndlessZ-PaperIAK2013"]


def validate(s, robot, z, R, grid=300, zoom=False):
    """Everything checkable on one traced slice, against the independent references."""
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    check_sides(s, robot, z, R)
    assert_grid(s, robot, z, R, n=grid, zoom=zoom)
    return assert_row_area(s, robot, z, R)


# ----------------------------------------------------------------------------------
# the references themselves
# ----------------------------------------------------------------------------------
def test_reference_quadrature_is_exact_on_polynomials():
    x = KRONROD_X
    for k in range(23):
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        assert KRONROD_W @ x**k == pytest.approx(exact, abs=1e-14)
    for k in range(14):
        exact = 2.0 / (k + 1) if k % 2 == 0 else 0.0
        assert GAUSS_W @ x**k == pytest.approx(exact, abs=1e-14)


def test_reference_determinant_is_a_cubic_and_exact_agrees():
    """GUIDE §4: f_S is a polynomial of degree <= 3 along any line; the exact and the float
    evaluations agree."""
    robot = perturbed_ipanema2(0)
    R = rpy(*TILT)
    rng = np.random.default_rng(1)
    for S in [(1, 2, 3, 4, 5, 6), (2, 3, 5, 6, 7, 8), (1, 3, 4, 6, 7, 8)]:
        p0, d = rng.uniform(-2, 2, 2), rng.normal(size=2)
        t = np.linspace(-3, 3, 12)
        f = determinant(robot, R, S, p0 + t[:, None] * d, 3.0)
        fit = np.polynomial.polynomial.Polynomial.fit(t, f, 3)
        assert np.max(np.abs(fit(t) - f)) <= 1e-10 * np.max(np.abs(f))
        exact = float(exact_determinant(robot, R, S, p0, 3.0))
        assert exact == pytest.approx(determinant(robot, R, S, p0[None], 3.0)[0], rel=1e-9)


def test_reference_row_area_of_a_box():
    """With bounds inside a rectangular cross-section the reference integrates the box."""
    robot = Robot.named("IPAnema 2")
    bounds = (-1.0, 2.0, -1.5, 0.5)
    area, err = row_area(robot, 3.0, None, bounds)
    assert area == pytest.approx(6.0, rel=1e-10) and err < 1e-9



def test_references_detect_small_errors():
    """The checks bite: a 1e-8 relative area error, a boundary point 1e-8 m off its curve
    and a reversed loop are all caught."""
    import dataclasses

    robot, R = perturbed_ipanema2(1), rpy(*TILT)
    z = 3.0
    s = trace_slice(robot, z, R, exhaustive=True)
    with pytest.raises(AssertionError, match="row-wise"):
        assert_row_area(dataclasses.replace(s, area=s.area * (1 + 1e-8)), robot, z, R)
    lp = s.loops[0]
    arc = next(a for a in lp.arcs if a.kind != "bound" and len(a.points) > 4)
    pts = arc.points.copy()
    pts[2] += 1e-8 * np.array([0.6, 0.8])
    moved = dataclasses.replace(arc, points=pts)
    bad = dataclasses.replace(lp, arcs=tuple(moved if a is arc else a for a in lp.arcs))
    with pytest.raises(AssertionError, match="from its curve"):
        check_curves(dataclasses.replace(s, loops=(bad,) + s.loops[1:]), robot, z, R)
    flipped = dataclasses.replace(lp, points=lp.points[::-1].copy())
    with pytest.raises(AssertionError, match="counter-clockwise"):
        check_loops(dataclasses.replace(s, loops=(flipped,) + s.loops[1:]))


# ----------------------------------------------------------------------------------
# library robots, identity and tilted, at mid-height
# ----------------------------------------------------------------------------------
# EndlessZ-PaperIAK2013 at identity, z = 1.5: the float point tests mis-bisect the tip of
# the triangle's corner (-0.85, -1.732051): on a row 5e-7 m above it the null-space test
# puts the slanted edge at 6.1e-7 m from the vertical one, exact rational Theorem 1 at
# 9.0e-7 m, where the traced line is (test_endlessz_corner_tip_exact); the row-wise
# reference's own Theorem 1 cross-check then fails.  (The old tracer traced a spurious
# 6e-6 m conic arc there.)
ENDLESSZ_REFERENCE = ("reference limit: the float row-wise reference mis-bisects the corner tip (-0.85, -1.732051) "
                      "within 1e-6 m; test_endlessz_corner_tip_exact checks the traced corner exactly")


@pytest.mark.parametrize("name, tilt", [
    pytest.param(n, t, id=_id(n, t),
                 marks=[pytest.mark.xfail(strict=False, reason=ENDLESSZ_REFERENCE)] if (n, t) == ("EndlessZ-PaperIAK2013", False) else [])
    for n in LIBRARY for t in (False, True)])
def test_library_slice(name, tilt):
    robot, R = Robot.named(name), rotation(tilt)
    z = mid_height(robot)
    s = trace_slice(robot, z, R, exhaustive=True)
    assert not s.empty
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# closed forms: rectangles
# ----------------------------------------------------------------------------------
def _edge(robot, z, start, direction, reach):
    """Boundary along a ray from an inside point, by bisection with Theorem 1 [m along the ray]."""
    lo, hi = 0.0, reach
    assert _inside(robot, start, z, None, method="hyperplane")[0]
    assert not _inside(robot, start + reach * direction, z, None, method="hyperplane")[0]
    while hi - lo > 1e-14 * reach:
        mid = 0.5 * (lo + hi)
        if _inside(robot, start + mid * direction, z, None, method="hyperplane")[0]:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# MACARM at 0.84: interior lines through the corners (a chain of cells starting in a
# corner sliver was once classified there: 4 dangling pieces, area 3.4454 vs 3.6783)
@pytest.mark.parametrize("name, z", [("IPAnema 2", 3.0), ("WDPSS", 2.0), ("MACARM", 1.17), ("MACARM", 0.84),
                                     ("IPAnema 2", 4.6)])
def test_rectangle_closed_form(name, z):
    """IPAnema 2 / WDPSS / MACARM at identity: x = const, y = const sides."""
    robot = Robot.named(name)
    s = trace_slice(robot, z, exhaustive=True)
    box = robot.frame_box
    c = box.mean(axis=0)[:2]
    reach = float(np.max(box[1] - box[0]))
    xr = c[0] + _edge(robot, z, c, np.array([1.0, 0.0]), reach)
    xl = c[0] - _edge(robot, z, c, np.array([-1.0, 0.0]), reach)
    yt = c[1] + _edge(robot, z, c, np.array([0.0, 1.0]), reach)
    yb = c[1] - _edge(robot, z, c, np.array([0.0, -1.0]), reach)
    assert s.area == pytest.approx((xr - xl) * (yt - yb), rel=1e-9)
    assert len(s.loops) == 1 and not s.loops[0].hole
    p = s.loops[0].points
    on_side = np.min(np.abs(np.column_stack([p[:, 0] - xl, p[:, 0] - xr, p[:, 1] - yb, p[:, 1] - yt])), axis=1)
    assert on_side.max() <= 1e-9 * reach
    assert all(arc.kind == "line" for arc in s.loops[0].arcs)
    check_loops(s)
    check_curves(s, robot, z, None)
    check_sides(s, robot, z, None)


# ----------------------------------------------------------------------------------
# randomly perturbed robots (true cubics)
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("seed, tilt", [(0, False), (1, True), (2, True), (3, False)])
def test_perturbed_ipanema2(seed, tilt):
    robot, R = perturbed_ipanema2(seed), rotation(tilt)
    z = 3.0
    s = trace_slice(robot, z, R, exhaustive=True)
    assert any(arc.kind == "cubic" for lp in s.loops for arc in lp.arcs)
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# cable counts: 7, 8 (above), 10, 12
# ----------------------------------------------------------------------------------
#: The 7-cable library robots lose their whole WCW at rpy TILT (checked by grids in
#: the sweep); a smaller tilt keeps it.
TILT7 = (2.0, -3.0, 4.0)


@pytest.mark.parametrize("name, angles, z, zoom", [
    ("Example spatial basic_7_cables", None, 0.5, False),
    ("spatial7cable (indev)", TILT7, 0.35, False),
    ("Example spatial alternative_7_cables", TILT7, 0.8, False),
    ("CDPR_7c_6Dof (indev)", TILT7, 2.0, False),
    ("CableMasterRobot", None, None, True),  # tiny (5.7e-5 m^2) cross-section with a sharp tip
    ("CableMasterRobot", (1.0, 1.0, 3.0), 0.45, True),  # ~1e-5 m^2
])
def test_seven_cables(name, angles, z, zoom):
    robot, R = Robot.named(name), (None if angles is None else rpy(*angles))
    assert robot.m == 7
    z = mid_height(robot) if z is None else z
    s = trace_slice(robot, z, R, exhaustive=True)
    assert not s.empty
    validate(s, robot, z, R, zoom=zoom)


def test_ten_cables_segesta():
    """m = 10, exhaustive (210 curves, ~15 s) and pruned, against the references."""
    robot = Robot.named("SEGESTA")
    assert robot.m == 10
    z, R = 0.5, rpy(*TILT)
    s = trace_slice(robot, z, R, exhaustive=True)
    validate(s, robot, z, R, grid=200)
    pruned = trace_slice(robot, z, R, prune=True)
    check_loops(pruned)
    assert pruned.area == pytest.approx(s.area, rel=1e-9)


@pytest.mark.slow
def test_twelve_cables():
    """m = 12 (924 curves), prune=True: the exhaustive arrangement (~426,000 curve pairs)
    is left out of benchmarks/bench_slice.py for needing several GB and minutes; the
    pruned one takes 23 s (idle 2-core machine) to 40 s (loaded), hence ``slow``."""
    robot = robot_12()
    z = 3.2
    grid = np.array([[x, y, z] for x in np.linspace(-3, 3, 7) for y in np.linspace(-2, 2, 5)])
    assert wrench_closure(robot, grid, None, method="hyperplane").any(), "the 12-cable robot must have a WCW"
    s = trace_slice(robot, z, None, prune=True)
    validate(s, robot, z, None, grid=200)


# ----------------------------------------------------------------------------------
# empty cross-sections
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("name, z", [("CoGiRo", 2.5), ("HRPCables", 1.5), ("IPAnema 2", 6.0), ("IPAnema 2", 0.0)])
def test_empty(name, z):
    """A suspended robot below its anchors, and planes above / below a frame."""
    robot = Robot.named(name)
    s = trace_slice(robot, z, exhaustive=True)
    assert s.empty and s.area == 0.0 and not s.loops and s.n_components == 0 and s.dangling == 0
    c, _ = grid_classification(robot, z, None, s.bounds, 150)
    assert not c.any()


# ----------------------------------------------------------------------------------
# topology: several components, holes (found by a seeded offline search, see the
# module docstring; hard-coded here and confirmed by grid labelling)
# ----------------------------------------------------------------------------------
def grid_topology(robot, z, R, bounds, n):
    """Connected components of the inside cells and holes (outside components not
    touching the border) of an n x n grid classification, with their areas [m^2]."""
    xmin, xmax, ymin, ymax = bounds
    x, y = np.linspace(xmin, xmax, n), np.linspace(ymin, ymax, n)
    X, Y = np.meshgrid(x, y)
    ins = _inside(robot, np.column_stack([X.ravel(), Y.ravel()]), z, R, tol=cdpr_design.closure.DEFAULT_TOL).reshape(n, n)
    cell = (x[1] - x[0]) * (y[1] - y[0])
    lab, n_in = ndimage.label(ins)
    out, n_out = ndimage.label(~ins)
    border = set(np.unique(np.concatenate([out[0], out[-1], out[:, 0], out[:, -1]]))) - {0}
    comp = ndimage.sum(np.ones_like(ins), lab, range(1, n_in + 1)) * cell
    holes = [a * cell for i, a in enumerate(ndimage.sum(np.ones_like(ins), out, range(1, n_out + 1)), 1) if i not in border]
    return sorted(comp, reverse=True), sorted(holes, reverse=True), lab, X, Y


TWO_COMPONENTS = [
    # (robot, rpy [deg], z [m])
    pytest.param("IPAnema 2", (20.370550012418754, 34.89912234561929, -1.7014862139951248), 3.2544114621350206,
                 id="IPAnema2-rpy(20.4,34.9,-1.7)"),
    pytest.param("Sample IPAnema 3", (22.065525180424018, 16.099247430144544, -27.07565332323439), 2.4900184229315725,
                 id="SampleIPAnema3-rpy(22.1,16.1,-27.1)"),
]


@pytest.mark.parametrize("name, angles, z", TWO_COMPONENTS)
def test_two_components(name, angles, z):
    robot, R = Robot.named(name), rpy(*angles)
    s = trace_slice(robot, z, R, exhaustive=True)
    assert s.n_components == 2 and s.n_holes == 0
    comp, holes, lab, X, Y = grid_topology(robot, z, R, s.bounds, 400)
    assert len(comp) == 2 and not holes
    # each traced loop contains the grid cells of exactly one grid component
    from matplotlib.path import Path

    pts = np.column_stack([X.ravel(), Y.ravel()])
    owners = []
    for lp in s.loops:
        inside = Path(lp.points).contains_points(pts).reshape(X.shape)
        labels = set(np.unique(lab[inside & (lab > 0)]))
        assert len(labels) == 1
        owners.append(labels.pop())
    assert len(set(owners)) == 2
    assert sorted((lp.area for lp in s.loops), reverse=True) == pytest.approx(comp, rel=2e-2)
    validate(s, robot, z, R)



def hole_robot():
    """A random 8-cable box robot whose cross-section has a hole (seeded search: m = 8,
    seed 795006255; anchors on the faces of [-4, 4] x [-3, 3] x [1, 5], attachments in
    [-0.6, 0.6]^3).  Numbers hard-coded, independent of numpy's generators."""
    base = [[2.4579427822678523, 3.0, 3.51885116296052],
            [1.522790648918539, -3.0, 2.366465911836279],
            [-1.3275827810176288, -3.0, 3.996592607880229],
            [2.2733186290357548, -3.0, 2.6891347369222207],
            [0.15670237737890336, 2.309505144562719, 5.0],
            [3.561583925194819, 1.0513875667198087, 1.0],
            [-4.0, 2.480513880209048, 3.641915837806755],
            [3.0002367902853218, -0.781348158180021, 5.0]]
    platform = [[-0.5749229792821917, -0.13143688917098167, 0.5024729328666669],
                [-0.17083962339471392, -0.3867041337293817, 0.06825414595408763],
                [-0.5678741142035645, -0.3073939120120462, 0.5522824812319981],
                [-0.21284346948557498, -0.5460839962543157, -0.11010719434207716],
                [0.27806820834012025, -0.09996892390231782, 0.08052888920445977],
                [0.38774245207712277, -0.43342816738044976, -0.4816073587375651],
                [-0.31918776280209166, -0.22222557393246656, 0.12842312541322598],
                [-0.4999926967387415, 0.3651641073957351, -0.5032257455173136]]
    return Robot(base=base, platform=platform, name="random box robot with a hole")


HOLE_CASE = ((5.770370203099288, -5.22532242705698, 6.802844965305856), 2.8702254554291713)


def test_hole():
    """One outer loop (4.667 m^2) with a 0.026 m^2 hole near (1.75, 0.95)."""
    robot = hole_robot()
    R, z = rpy(*HOLE_CASE[0]), HOLE_CASE[1]
    s = trace_slice(robot, z, R, exhaustive=True)
    assert s.n_components == 1 and s.n_holes == 1
    hole = next(lp for lp in s.loops if lp.hole)
    outer = next(lp for lp in s.loops if not lp.hole)
    comp, holes, lab, X, Y = grid_topology(robot, z, R, s.bounds, 600)
    # the grid shows the hole (its largest enclosed outside component), the same size,
    # and every one of its cells is inside the traced hole
    assert holes and holes[0] == pytest.approx(-hole.area, rel=5e-2)
    from matplotlib.path import Path

    xmin, xmax, ymin, ymax = s.bounds
    xy = np.column_stack([X.ravel(), Y.ravel()])
    in_hole = Path(hole.points).contains_points(xy)
    grid_out = ~(lab.ravel() > 0)
    assert grid_out[in_hole].mean() > 0.9  # the traced hole is outside on the grid
    in_outer = Path(outer.points).contains_points(xy) & ~in_hole
    assert (~grid_out[in_outer]).mean() > 0.995  # the rest of the loop is inside
    assert comp[0] == pytest.approx(s.area, rel=1e-2)
    validate(s, robot, z, R)


# ----------------------------------------------------------------------------------
# bounds
# ----------------------------------------------------------------------------------
def test_bounds_inside_the_cross_section():
    """Bounds strictly inside IPAnema 2's rectangle: the result is the bounds box."""
    robot, z = Robot.named("IPAnema 2"), 3.0
    bounds = (-1.0, 2.0, -1.5, 0.5)
    s = trace_slice(robot, z, None, bounds, exhaustive=True)
    assert s.touches_bounds and s.bounds == bounds
    assert s.area == pytest.approx(6.0, rel=1e-12)
    assert len(s.loops) == 1 and all(arc.kind == "bound" for arc in s.loops[0].arcs)
    check_loops(s)
    check_bound_arcs(s)


def test_bounds_clip_a_rectangle():
    """Bounds across IPAnema 2's rectangle [-3.21, 3.21] x [-2.796875, 2.796875]."""
    robot, z = Robot.named("IPAnema 2"), 3.0
    full = trace_slice(robot, z, exhaustive=True)
    xs = [p for lp in full.loops for p in lp.points[:, 0]]
    ys = [p for lp in full.loops for p in lp.points[:, 1]]
    xr, yt = max(xs), max(ys)
    bounds = (2.0, 5.0, -1.0, 4.0)
    s = trace_slice(robot, z, None, bounds, exhaustive=True)
    assert s.touches_bounds
    assert s.area == pytest.approx((xr - 2.0) * (yt + 1.0), rel=1e-9)
    assert xr == pytest.approx(3.21, abs=1e-12) and yt == pytest.approx(2.796875, abs=1e-12)
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, None)
    assert_row_area(s, robot, z, None)


@pytest.mark.parametrize("name, tilt, frac", [("COPacabana_Handling", True, 0.6), ("The Cable Robot Simulator", False, 0.5),
                                              ("IPAnema 1 IROS_CASPR_2016", True, 0.45)])
def test_bounds_clip_a_curved_cross_section(name, tilt, frac):
    robot, R = Robot.named(name), rotation(tilt)
    z = mid_height(robot)
    full = trace_slice(robot, z, R, exhaustive=True)
    pts = np.concatenate([lp.points for lp in full.loops])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, h = 0.5 * (lo + hi), 0.5 * frac * (hi - lo)
    bounds = (c[0] - h[0], c[0] + h[0] * 1.3, c[1] - h[1] * 0.8, c[1] + h[1])
    s = trace_slice(robot, z, R, bounds, exhaustive=True)
    assert s.touches_bounds and 0 < s.area < full.area
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    check_sides(s, robot, z, R)
    assert_grid(s, robot, z, R)
    assert_row_area(s, robot, z, R)


# ----------------------------------------------------------------------------------
# robustness sweep over the library
# ----------------------------------------------------------------------------------
SWEEP_ROBOTS = [e.name for e in library.entries() if not e.suspended and e.m <= 9]
SWEEP_HEIGHTS = (0.25, 0.5, 0.75)


@pytest.mark.parametrize("name", SWEEP_ROBOTS)
def test_library_sweep(name):
    """Every fully-constrained library robot (m <= 9; SEGESTA, m = 10, has its own test),
    2 orientations x 3 heights: no exception, closed loops, area within a 200 x 200 grid
    bracket."""
    robot = Robot.named(name)
    box = robot.frame_box
    failures = []
    for tilt in (False, True):
        R = rotation(tilt)
        for f in SWEEP_HEIGHTS:
            z = float(box[0, 2] + f * (box[1, 2] - box[0, 2]))
            try:
                s = trace_slice(robot, z, R, exhaustive=True)
                check_loops(s)
                lo, hi = grid_bracket(robot, z, R, s.bounds, 200)
                if hi == 0 and s.area > 0:
                    # smaller than the grid's cells: zoom on it (an independent grid still)
                    assert_grid(s, robot, z, R, n=200, zoom=True)
                else:
                    assert lo - 1e-9 <= s.area <= hi + 1e-9, f"traced {s.area!r} outside the grid bracket [{lo!r}, {hi!r}]"
            except Exception as e:  # collect every failing slice of this robot
                failures.append(f"z={z!r}, rotation={'rpy' + str(TILT) if tilt else 'identity'}: {type(e).__name__}: {e}")
    assert not failures, "\n".join(failures)


# ----------------------------------------------------------------------------------
# invariance
# ----------------------------------------------------------------------------------
def _vertices(s):
    return np.concatenate([arc.points[[0, -1]] for lp in s.loops for arc in lp.arcs])


def _same_vertices(a, b, tol):
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return max(d.min(axis=1).max(), d.min(axis=0).max()) <= tol


INVARIANCE = [pytest.param("COPacabana_Handling", True, id="COPacabana-tilted"),
              pytest.param("COPacabana_Handling", False, id="COPacabana-identity"),
              pytest.param("IPAnema 1 IROS_CASPR_2016", False, id="IPAnema1IROS-identity"),
              pytest.param("perturbed", True, id="perturbed-tilted")]


def _robot(name):
    return perturbed_ipanema2(5) if name == "perturbed" else Robot.named(name)


@pytest.mark.parametrize("name, tilt", INVARIANCE)
def test_translation_invariance(name, tilt):
    robot, R = _robot(name), rotation(tilt)
    z = mid_height(robot)
    d = np.array([12.5, -7.25, 3.125])
    moved = Robot(base=robot.base + d, platform=robot.platform)
    s = trace_slice(robot, z, R, exhaustive=True)
    t = trace_slice(moved, z + d[2], R, exhaustive=True)
    assert t.area == pytest.approx(s.area, rel=1e-9)
    assert len(t.loops) == len(s.loops) and t.n_holes == s.n_holes
    L = frame_scale(robot)
    assert _same_vertices(_vertices(s) + d[:2], _vertices(t), 1e-9 * L)
    for a, b in zip(sorted(lp.area for lp in s.loops), sorted(lp.area for lp in t.loops)):
        assert b == pytest.approx(a, rel=1e-9)


@pytest.mark.parametrize("name, tilt", INVARIANCE)
def test_mirror_invariance(name, tilt):
    """x -> -x on base and platform (cable order kept); the rotation is conjugated."""
    robot, R = _robot(name), rotation(tilt)
    z = mid_height(robot)
    M = np.diag([-1.0, 1.0, 1.0])
    mirrored = Robot(base=robot.base @ M, platform=robot.platform @ M)
    RM = None if R is None else M @ R @ M
    s = trace_slice(robot, z, R, exhaustive=True)
    t = trace_slice(mirrored, z, RM, exhaustive=True)
    assert t.area == pytest.approx(s.area, rel=1e-9)
    assert len(t.loops) == len(s.loops)
    L = frame_scale(robot)
    assert _same_vertices(_vertices(s) * [-1.0, 1.0], _vertices(t), 1e-9 * L)
    check_loops(t)


# ----------------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("z", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_z(z):
    with pytest.raises(InputError):
        trace_slice(Robot.named("IPAnema 2"), z)


@pytest.mark.parametrize("bounds", [(1.0, 1.0, -1.0, 1.0), (2.0, 1.0, -1.0, 1.0), (-1.0, 1.0, 1.0, 1.0),
                                    (-1.0, 1.0, 2.0, -2.0), (-1.0, float("nan"), -1.0, 1.0), (-1.0, 1.0, -1.0, float("inf")),
                                    (-1.0, 1.0, -1.0)])
def test_bad_bounds(bounds):
    with pytest.raises(InputError):
        trace_slice(Robot.named("IPAnema 2"), 3.0, None, bounds)


def test_exported_at_package_level():
    if hasattr(cdpr_design, "trace_slice"):
        assert cdpr_design.trace_slice is trace_slice



# ----------------------------------------------------------------------------------
# tracer bugs found by the search (open ones are xfail(strict): remove the mark when fixed)
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("name, angles, z", [
    # raised ValueError in curves._maybe_reducible when no curve of a degree group had a
    # real asymptotic direction (all 7 conics ellipses); fixed in 12dacfe
    ("Example spatial basic_7_cables", (5.060242899812053, -3.1295978412690957, -34.37354524504528), 0.515346208925724),
    ("IPAnema 1", (-1.9670022383699504, 2.3480050370388383, -27.643962644836236), 1.2519927758925946),
    ("Example spatial basic_8_cables", (21.469428424653408, -7.36596504662289, -33.95094921371394), 0.9615285408980443),
    ("Segesta (WireX)", (7.729595251713818, 17.68833070893475, 33.385740923308546), 0.8762117156032526),
    ("CDPR_7c_6Dof (indev)", (-7.334159217295699, 24.0150749980465, 30.656904862133857), 2.313873935596705),
])
def test_search_found_no_real_asymptote(name, angles, z):
    robot, R = Robot.named(name), rpy(*angles)
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    assert_grid(s, robot, z, R, n=200)


def test_search_found_broken_loop():
    """Loop 1 jumped 1.16 m from (0.339, 3.819) (end of arc 2, S=(2,4,5,6,7,8)) to (0.864,
    2.788) (start of arc 3, S=(3,4,5,6,7,8)); area 23.44 m^2 vs grid bracket [26.24, 27.48].
    A chain of inherited cells had been classified in its first cell, a sliver at a point
    where several curves meet; fixed by testing each chain at its widest cell."""
    robot = Robot.named("Sample IPAnema 3")
    R, z = rpy(-20.435181259506855, 4.182083330287249, -15.422662942825362), -0.08203215679592801
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    assert_grid(s, robot, z, R, n=300)


# Found by the quickstart study (trial 5 of the first run): a symmetric posts design at
# the height of its own flat face (four cables horizontal at z = 0.75104).  Two 6-sets
# with four of those cables vanish identically there; rounding left them as near-constant
# "lines" whose far-away roots were followed: one 280k-point loop of 6.9e13 m² on some
# machines.  Fixed by dividing out the face factor (section/minors.py) and dropping
# components with no zero in the box (a proof, curves.no_zero_in_box).
QUICKSTART_BLOWUP = {"base0_h": 0.11827442586893322, "attach0_x": 0.6399210213275238, "attach0_y": 0.1433532874090464,
                     "attach0_z": 0.9446689170495839, "base1_h": 0.5218483217500717, "attach1_x": 0.4146619399905236,
                     "attach1_y": 0.26455561210462697, "attach1_z": 0.7742336894342167}


def _quickstart_design():
    from pathlib import Path

    from cdpr_design.design import StudyConfig

    config = StudyConfig.from_toml(Path(__file__).resolve().parents[1] / "studies" / "quickstart.toml")
    return config.designs[8].robot(QUICKSTART_BLOWUP)


@pytest.mark.parametrize("dz", [0.0, 1e-9, -1e-9, 1e-6, -1e-6, 1e-4,
                                -1e-4])
def test_quickstart_design_at_its_face(dz):
    robot = _quickstart_design()
    z = 0.7510398584270692 + dz
    s = trace_slice(robot, z, exhaustive=True)
    validate(s, robot, z, None)


# IPAnema 2 at identity: four cables horizontal at z = 4.75 (top face) and z = 0.25
# (bottom face).  Within 1e-9 of a face the numeric point tests' margins vanish with the
# distance (the null-space test at its default tolerance called z = 4.75 - 1e-9 empty);
# the tracer's sign test on the face-divided minors does not.  References: the row-wise
# bisection with Theorem 1 (validate), and the closed-form rectangle where it applies.
@pytest.mark.parametrize("z, empty", [
    (4.75, True), (4.75 - 1e-9, False), (4.75 - 1e-6, False), (4.74999, False),
    (4.75 - 1e-3, False), (4.75 + 1e-9, True), (0.25, True), (0.25 + 1e-9, False),
    (0.25 + 1e-6, False), (0.25 + 1e-5, False),
    (0.25 + 1e-3, False), (0.25 - 1e-9, True),
])
def test_ipanema2_at_its_flat_faces(z, empty):
    robot = Robot.named("IPAnema 2")
    s = trace_slice(robot, z, exhaustive=True)
    check_loops(s)
    assert s.dangling == 0 and np.isfinite(s.area)
    if empty:
        assert s.empty and s.area == 0.0
        side = 1e-4 if z > 1 else -1e-4  # far enough from the face for the point test to decide
        x, y = np.meshgrid(np.linspace(-3.5, 3.5, 41), np.linspace(-2.5, 2.5, 31))
        assert not wrench_closure(robot, np.c_[x.ravel(), y.ravel(), np.full(x.size, z + side)]).any()
        return
    # closed form: a rectangle about the centre.  The numeric point tests' margins vanish
    # with the distance to the face, so its sides are checked with Theorem 1 in exact
    # rational arithmetic (exact_inside), 1e-9 of the frame either side of the traced side.
    assert len(s.loops) == 1 and not s.loops[0].hole
    pts = np.abs(s.loops[0].points)
    a0, b0 = pts.max(axis=0)
    a = pts[pts[:, 1] < b0 / 2, 0].max()  # the sides' middles (vertices are merged clusters)
    b = pts[pts[:, 0] < a0 / 2, 1].max()
    assert s.area == pytest.approx(4 * a * b, rel=1e-10)
    d = 1e-9 * frame_scale(robot)
    for sign in (1, -1):
        assert exact_inside(robot, (sign * (a - d), 0.0), z) and not exact_inside(robot, (sign * (a + d), 0.0), z)
        assert exact_inside(robot, (0.0, sign * (b - d)), z) and not exact_inside(robot, (0.0, sign * (b + d)), z)


def exact_inside(robot, xy, z, R=None) -> bool:
    """Theorem 1 with exact rational determinants: every hyperplane through five independent
    columns has a column strictly on each side (and rank W = 6)."""
    m, full_rank = robot.m, False
    for T in itertools.combinations(range(1, m + 1), 5):
        sides = [exact_determinant(robot, R, T + (j,), xy, z) for j in range(1, m + 1) if j not in T]
        if any(sides):
            full_rank = True
            if not (any(x > 0 for x in sides) and any(x < 0 for x in sides)):
                return False
    return full_rank


def test_endlessz_corner_tip_exact():
    """The traced triangle of EndlessZ at identity, z = 1.5, is right at its corner tip:
    exact rational Theorem 1 across its two sides 5e-7 m from the vertex."""
    robot = Robot.named("EndlessZ-PaperIAK2013")
    s = trace_slice(robot, 1.5, exhaustive=True)
    check_loops(s)
    assert len(s.loops) == 1 and [a.kind for a in s.loops[0].arcs] == ["line"] * 3
    pts = s.loops[0].points
    corner = pts[np.argmin(np.hypot(*(pts - [-0.85, -1.732051]).T))]
    assert np.hypot(*(corner - [-0.85, -1.732051])) < 1e-9
    y = corner[1] + 5e-7
    # the slanted side through the corner and (2.15, 0): its abscissa on the row y
    x_edge = corner[0] + (y - corner[1]) * (2.15 - corner[0]) / (0.0 - corner[1])
    d = 2e-8
    assert not exact_inside(robot, (corner[0] - d, y), 1.5)
    assert exact_inside(robot, (corner[0] + d, y), 1.5)
    assert exact_inside(robot, (x_edge - d, y), 1.5)
    assert not exact_inside(robot, (x_edge + d, y), 1.5)


# IPAnema 2 pitched 5° (an orientation of 'tilt:5'): every 6-set that contains the
# 5-set {2, 3, 6, 7, 8} passes through the points where those five columns are
# dependent, so three curves meet at one corner of the cross-section.  A line factor
# left after dividing out two far lines was 3e-10 off its curve, its intersection with a
# curve at 0.0026 rad moved by 4e-7 m, and a sliver arc on 1-2-3-6-7-8 came and went
# with the height (181 changes of type between 716 heights: the evaluator bracketed
# each).  The corner is found here by exact rational Newton-free bounds on the curves.
PITCHED_HEIGHTS = (4.6608934735565235, 4.663032496964507, 4.670926722473509, 4.68117306793237)


@pytest.mark.parametrize("z", PITCHED_HEIGHTS)
def test_three_curves_through_one_corner_make_one_vertex(z):
    robot, R = Robot.named("IPAnema 2"), rpy(0.0, 5.0, 0.0)
    s = trace_slice(robot, z, R, exhaustive=True)
    check_loops(s)
    arcs = [a for lp in s.loops for a in lp.arcs]
    assert [a.combination for a in arcs].count((1, 2, 3, 6, 7, 8)) == 0  # no sliver
    # the corner between 2-3-4-6-7-8 and 2-3-5-6-7-8 lies on all three curves
    k = next(i for i, a in enumerate(arcs) if a.combination == (2, 3, 4, 6, 7, 8))
    assert arcs[(k + 1) % len(arcs)].combination == (2, 3, 5, 6, 7, 8)
    corner = arcs[k].points[-1]
    for S in [(2, 3, 4, 6, 7, 8), (1, 2, 3, 6, 7, 8), (2, 3, 5, 6, 7, 8)]:
        assert min(exact_distance_along(robot, R, S, corner, nrm, z, 1e-6) for nrm in ((1.0, 0.0), (0.0, 1.0))) < 1e-11


def test_a_10_cable_design_of_the_cable_count_study_closes_its_loops():
    """Trial 189 of a 1-hour cable-count run under seed 1 (stop 24): the run's only
    warning, 334 pieces open with every curve arranged (210), after the candidates did not
    settle (145 s).  A curve's vertical tangent was lost: 2e-5 away from the fold in u,
    the curve's two roots in v are a complex pair, and only they were tried as the
    critical point's v (its derivative's root there is simple).  Now ~1 s; the
    exhaustive arrangement gives the same two loops (28.870616 and 0.258982 m^2, area
    equal to 2e-15)."""
    from pathlib import Path

    robot = Robot.from_toml(Path(__file__).parent / "data" / "cable_count_seed1_trial_189.toml")
    z, R = 2.712387367426766, np.eye(3)
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 2
    validate(s, robot, z, R, grid=200)


def test_two_crossings_at_nearly_one_abscissa_are_both_found():
    """The cable-count study's 7-cable height (above): curves 1-2-3-4-5-7 and 1-2-3-5-6-7
    cross twice 2e-5 apart in u, on two branches.  Their resultant's rounding turns the
    pair of close roots into a complex pair; both crossings are still tried, and each
    lies on both curves by the exact determinant."""
    from pathlib import Path
    from cdpr_design.section import poly
    from cdpr_design.section.intersect import intersect_pairs

    robot = Robot.from_toml(Path(__file__).parent / "data" / "cable_count_trial_234.toml")
    z = 2.2798500597820466
    s = trace_slice(robot, z, exhaustive=True)
    frame = s.arrangement.frame
    sets = [(1, 2, 3, 4, 5, 7), (1, 2, 3, 5, 6, 7)]
    C = np.array([next(c["coefficients"] for c in s.arrangement.curves if c["combinations"] == (S,)) for S in sets])
    corners = frame.to_local(np.array([[s.bounds[i], s.bounds[j]] for i in (0, 1) for j in (2, 3)]))
    urange = (corners[:, 0].min(), corners[:, 0].max())
    pts, _, _ = intersect_pairs(C, poly.degrees_in_v(C, 1e-12), np.array([[0, 1]]), urange)
    close = pts[np.abs(pts[:, 0] - 0.63334) < 1e-4]
    close = close[np.argsort(close[:, 1])]
    close = close[np.r_[True, np.hypot(*np.diff(close, axis=0).T) > 1e-6]] if len(close) else close
    assert len(close) == 2 and abs(close[0, 1] - close[1, 1]) > 0.1
    for p in frame.to_world(close):
        for S in sets:
            assert min(exact_distance_along(robot, None, S, p, nrm, z, 1e-6) for nrm in ((1.0, 0.0), (0.0, 1.0))) < 1e-10


def test_curves_that_do_not_meet_give_no_intersection():
    """Pairs whose resultant has no root in the u-range (two parallel lines, and a line
    beside a circle): no point, and no error (a sampled overnight design's set
    cross-section, traced one orientation at a time in a box no curve crossed, raised
    there)."""
    from cdpr_design.section.intersect import intersect_pairs

    C = np.zeros((3, 4, 4))
    C[0, 0, 0], C[0, 0, 1] = -0.5, 1.0  # v = 0.5
    C[1, 0, 0], C[1, 0, 1] = 0.5, 1.0  # v = -0.5
    C[2, 0, 0], C[2, 2, 0], C[2, 0, 2] = -0.01, 1.0, 1.0  # u² + v² = 0.01
    pts, owner, residual = intersect_pairs(C, np.array([1, 1, 2]), np.array([[0, 1], [2, 0]]), (-1.0, 1.0))
    assert pts.shape == (0, 2) and owner.shape == (0,) and residual.shape == (0,)


def test_a_cluster_of_thousands_of_intersections_is_split_in_bounded_memory():
    """Next to a post, one merge cluster held 26,425 intersections and its distance matrix
    needed 10 GB.  Three chains of well-conditioned points (3e-10 apart, uncertainty 1e-10:
    linked below 4e-10) separated by gaps of 1e-9, and tangential points each 2e-10 off
    one chain: three points, found with numpy's peak allocation far below one dense matrix."""
    import tracemalloc
    from cdpr_design.section.arrangement import _split_clusters

    n = 2000  # per chain
    chains = [np.column_stack([x0 + 3e-10 * np.arange(n), np.zeros(n)]) for x0 in (0.0, 7e-7, 1.4e-6)]
    sure = np.concatenate(chains)
    tangential = sure[::50] + [0.0, 2e-10]
    pts = np.concatenate([sure, tangential])
    radius = np.r_[np.full(len(sure), 1e-10), np.full(len(tangential), 1e-7)]
    order = np.random.default_rng(0).permutation(len(pts))
    tracemalloc.start()
    label = _split_clusters(np.zeros(len(pts), dtype=int), pts[order], radius[order])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    chain = np.r_[np.repeat([0, 1, 2], n), np.repeat([0, 1, 2], n // 50)][order]
    assert label.max() == 2
    assert all(len(set(label[chain == c])) == 1 for c in range(3))
    assert peak < len(pts) ** 2 * 8 / 4, f"peak {peak / 1e6:.0f} MB"


def test_an_arrangement_too_large_for_one_sweep_is_swept_in_runs(monkeypatch):
    """All 462 curves of an 11-cable design of the cable-count study (seed 1, trial 286)
    next to a post (z = 0.985457 m) met at 366,696 special points: the sweep asked for
    24 GB and was killed.  Swept in runs of slabs it takes 1.5 GB (588 s; area equal to
    the candidate curves' to 1e-16).  Here a 9-cable library robot, arranged whole in runs
    of a few slabs (the 11-cable height is too slow for the suite): the runs' cells
    inherit their chains' classes across runs, the traced boundary passes the independent
    references, and numpy's peak allocation in the sweep is a fraction of one run's."""
    import tracemalloc
    from cdpr_design.section import arrangement, trace

    robot, z, R = library.load("EndlessZ-PaperIAK2013"), 1.8462, np.eye(3)
    swept = []

    def measured(*args, **kw):
        tracemalloc.start()
        sw = arrangement.sweep(*args, **kw)
        swept.append((sw, tracemalloc.get_traced_memory()[1]))
        tracemalloc.stop()
        return sw

    monkeypatch.setattr(trace, "sweep", measured)
    whole = trace_slice(robot, z, R, exhaustive=True)
    monkeypatch.setattr(arrangement, "CHUNK_PIECES", 500)
    s = trace_slice(robot, z, R, exhaustive=True)
    (one, one_peak), (sw, peak) = swept
    assert one.complete and not sw.complete and sw.n_cells == one.n_cells > 20 * 500  # tens of runs
    assert np.all(sw.below != sw.above) and len(sw.slab) == np.count_nonzero(one.below != one.above)
    assert peak < one_peak / 4, f"peak {peak / 1e6:.2f} MB in runs, {one_peak / 1e6:.2f} MB at once"
    assert s.area == pytest.approx(whole.area, rel=1e-13, abs=0) and len(s.loops) == len(whole.loops) == 1
    validate(s, robot, z, R, grid=200)


def test_an_11_cable_height_next_to_a_post_is_traced_from_few_curves():
    """The 11-cable height above (hundreds of curves through the post's point), traced as
    the evaluator does: from a dozen candidate curves, closed, and right by the
    independent references.  All 462 curves arranged (588 s, 1.5 GB) give 0.30455297953342514
    m^2, equal to 1e-16."""
    from pathlib import Path

    robot = Robot.from_toml(Path(__file__).parent / "data" / "cable_count_seed1_trial_286.toml")
    z, R = 0.985457355494035, np.eye(3)
    s = trace_slice(robot, z, R, prune=True)
    assert s.dangling == 0 and len(s.loops) == 1 and len(s.arrangement.curves) < 30
    assert s.area == pytest.approx(0.30455297953342514, rel=1e-12)
    validate(s, robot, z, R, grid=200)


def test_a_touching_vertex_split_in_three_by_rounding_is_joined_again():
    """Two loops touching at O (a figure eight), whose two arrivals at O ended on two
    special points 6e-11 apart and whose two departures start from a third (EndlessZ
    tilted 10° at z = 0.02605 m, one rounding away from this): the vertex two starts
    short takes both arrivals, and both loops close."""
    from cdpr_design.section.loops import Trace, _balance, chain_loops

    O, P1, P2, Q1, Q2 = (0.0, 0.0), (0.2, 0.0), (0.1, 0.2), (-0.2, 0.0), (-0.1, -0.2)  # lobes counter-clockwise

    def piece(a, b, ends):
        return Trace(0, np.array([a, b]), 0.0, ends)

    traces = [piece(P1, P2, (7, 9)), piece(P2, (0.0, 6e-11), (9, 5)), piece(O, P1, (5, 7)),
              piece(Q1, Q2, (3, 1)), piece(Q2, (0.0, -4e-11), (1, 5)), piece(O, Q1, (5, 3))]
    ids = np.array([[1, 2], [2, 11], [10, 1], [3, 4], [4, 12], [10, 3]])
    assert chain_loops(traces, ids)[1] > 0  # as split, pieces dangle
    joined = _balance(traces, ids)
    assert len(set(joined[[2, 5], 0]) | set(joined[[1, 4], 1])) == 1
    loops, dangling = chain_loops(traces, joined)
    assert dangling == 0 and sorted(len(lp.traces) for lp in loops) == [3, 3]


def test_a_7_cable_design_of_the_cable_count_study_closes_its_loops():
    """Trial 234 of a 1-hour cable-count run (stop 23): the study's only warning.  Two
    curves sharing five cables cross twice 2e-5 apart in u (on different branches); the
    resultant's rounding made that pair of close real roots a complex pair (imaginary
    part 1.2e-5 of the half-range, above the old 1e-5 cut), both crossings were lost,
    and 7 pieces dangled."""
    from pathlib import Path

    robot = Robot.from_toml(Path(__file__).parent / "data" / "cable_count_trial_234.toml")
    z = 2.2798500597820466
    s = trace_slice(robot, z, exhaustive=True)
    assert s.dangling == 0
    assert len(s.loops) == 2
    R = np.eye(3)
    check_loops(s)
    check_bound_arcs(s)
    check_curves(s, robot, z, R)
    # the large loop ends in a needle of 1.1e-4 rad at the point where all 7 curves meet:
    # sides are checked 8e-9 m away, from 8e-4 m of the arc ends (the needle is 9e-8 wide there)
    check_sides(s, robot, z, R, rel_delta=1e-9, ends=1e5)
    assert_grid(s, robot, z, R, n=200)
    assert_row_area(s, robot, z, R)


def test_a_thin_window_is_traced_with_every_curve():
    """IPAnema 2 at z = 0.72184 m under the tilt:10 set's orientation 1, in a window
    6.2e-5 m wide and 5.6 m long about the set's sliver there: a line of the 6-set
    (3, ..., 8) crosses the window from one long side to the other and cuts off its last
    4.7 %.  The candidate lines, 1/65 of the window apart, each cross a piece of it as
    short as its width, and none crossed that line (the whole window, 4.9 % too much, up
    to windows 10x wider).  Bounds thinner than MIN_ASPECT are arranged with every curve.
    Reference: a 400 x 400 grid of the numeric point test."""
    from cdpr_design.orientations import orientation_set
    from cdpr_design.section.trace import MIN_ASPECT

    robot, R, z = Robot.named("IPAnema 2"), orientation_set("tilt:10")[1], 0.72184
    window = (-3.093456134892658e-05, 3.093456135571876e-05, -2.817603096730647, 2.8176030967306467)
    assert (window[1] - window[0]) < MIN_ASPECT * (window[3] - window[2])
    s = trace_slice(robot, z, R, bounds=window, prune=True)
    check_loops(s)
    full = (window[1] - window[0]) * (window[3] - window[2])
    assert 0.9 * full < s.area < 0.97 * full  # the strip the line cuts off is there
    assert_grid(s, robot, z, R, n=400)


def _hadamard_ratio(robot, R, S, xy, z):
    """|det| of the 6 columns [l_i ; (R b_i) x l_i], i in S (1-based), over the product of
    their norms, at plane points (n, 2): 0 on the curve f_S = 0, ~1 far from it."""
    idx = np.asarray(S) - 1
    rb = robot.platform[idx] @ np.asarray(R).T
    p = np.column_stack([xy, np.full(len(xy), float(z))])
    l = robot.base[idx][None] - p[:, None, :] - rb[None]
    M = np.concatenate([l, np.cross(rb[None], l)], axis=2)
    return np.abs(np.linalg.det(M)) / np.prod(np.linalg.norm(M, axis=2), axis=1)


@pytest.mark.parametrize("name, z, tilt", [
    ("SeGeSTA (cdpyr)", 0.0, None), ("IPAnema 1", 1.333, None), ("EndlessZ-PaperIAK2013", 1.0, None),
    ("Example spatial basic_8_cables", 0.5, None), ("MACARM", 1.0, None),
    ("SeGeSTA (cdpyr)", 0.1, "tilt:5"), ("EndlessZ-PaperIAK2013", 1.0, "tilt:5")])
def test_an_arc_lists_every_6_set_whose_curve_carries_it(name, z, tilt):
    """On symmetric robots one boundary line lies on up to 16 curves, of which the candidate
    curves keep a few (other ones at other heights).  Every (orientation, 6-set) an arc
    lists has its determinant, evaluated directly, vanish along the arc (Hadamard ratio
    <= 1e-12; traced: <= 3e-16), every other one that does not vanish on the whole plane
    stays away from it somewhere on the arc (>= 1e-8; traced: >= 1.1e-6); and the
    exhaustive arrangement lists the same.  Before, the candidates' trace listed 3 of 8
    on SeGeSTA (cdpyr), and labelled the arc by another 6-set than the exhaustive one."""
    from cdpr_design.orientations import orientation_set

    robot = Robot.named(name)
    Rs = orientation_set(tilt) if tilt else np.eye(3)[None]
    sl = trace_slice(robot, z, Rs if tilt else None, prune=True)
    rng = np.random.default_rng(0)
    b = sl.bounds
    plane = np.column_stack([rng.uniform(b[0], b[1], 16), rng.uniform(b[2], b[3], 16)])
    sets = list(itertools.combinations(range(1, robot.m + 1), 6))
    arcs = [a for lp in sl.loops for a in lp.arcs if a.kind != "bound"]
    assert arcs and any(len(a.combinations) > 1 for a in arcs)
    for a in arcs:
        pts = a.points[np.linspace(1, len(a.points) - 2, 9).round().astype(int)]
        listed = set(zip(a.orientations or (0,) * len(a.combinations), a.combinations))
        for o, R in enumerate(Rs):
            for S in sets:
                on_arc = _hadamard_ratio(robot, R, S, pts, z).max()
                if (o, S) in listed:
                    assert on_arc <= 1e-12, (a.combination, o, S, on_arc)
                elif _hadamard_ratio(robot, R, S, plane, z).max() > 1e-12:  # not zero on the plane
                    assert on_arc >= 1e-8, (a.combination, o, S, on_arc)
    if not tilt:
        full = trace_slice(robot, z, prune=False)
        assert sorted(a.combinations for lp in full.loops for a in lp.arcs) == \
            sorted(a.combinations for lp in sl.loops for a in lp.arcs)
