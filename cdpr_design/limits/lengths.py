"""Cable length limits, exact.

Cable i has length ``|A_i - p - R b_i| = |p - a_i|`` with ``a_i = A_i - R b_i``: a range
``[L_min, L_max]`` keeps p in a spherical shell about ``a_i``, whose cross-section at
height z is the annulus of centre ``a_i``'s (x, y) and radii
``sqrt(L² - (z - a_iz)²)`` (no inner circle where ``|z - a_iz| >= L_min``, nothing where
``|z - a_iz| > L_max``).

:func:`limited_area` computes the area of a polygonal region intersected with disks
and minus disks **exactly** (closed forms, no polygonised circles): a sweep in x between
every abscissa where the combinatorics can change (polygon vertices, circle extremes,
edge-circle and circle-circle intersections); in each piece every interval of the
vertical line through the region is bounded by one polygon edge (linear: trapezoid) or
one circle arc (``∫ sqrt(ρ² - u²) du`` in closed form) above and below.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..rotation import as_rotation

__all__ = [
    "check_lengths",
    "cable_lengths",
    "length_ok",
    "annuli",
    "Annulus",
    "limited_area",
    "length_limits",
]


@dataclass(frozen=True)
class Annulus:
    """Cross-section of cable i's shell: centre (2,) [m], inner and outer radii [m].

    ``outer`` is NaN when the plane misses the shell (no position is allowed), ``inner``
    0 when the plane misses the inner sphere.

    Attributes
    ----------
    cable : int
        0-based
    centre : np.ndarray
    inner : float
    outer : float
    """

    cable: int  # 0-based
    centre: np.ndarray
    inner: float
    outer: float


def check_lengths(lengths, m: int, where: str = "cable lengths") -> np.ndarray:
    """Validate a length range: one ``[L_min, L_max]`` for all cables or (m, 2) [m].

    Raises InputError unless finite with 0 <= L_min <= L_max.
    """
    try:
        arr = np.asarray(lengths, dtype=float)
    except (TypeError, ValueError):
        raise InputError(
            f"{where}: expected [L_min, L_max] numbers [m], got {lengths!r}"
        ) from None
    if arr.shape == (2,):
        arr = np.tile(arr, (m, 1))
    if arr.shape != (m, 2):
        raise InputError(
            f"{where}: expected one [L_min, L_max] or {m} of them (one per cable), got "
            f"shape {arr.shape}"
        )
    for i, (lo, hi) in enumerate(arr, start=1):
        if not (np.isfinite(lo) and np.isfinite(hi)) or lo < 0 or lo > hi:
            raise InputError(
                f"{where}: cable {i}: expected finite 0 <= L_min <= L_max [m], got [{lo:g}, "
                f"{hi:g}]"
            )
    return arr


def length_limits(robot, lengths=None) -> np.ndarray | None:
    """The length ranges (m, 2) [m]: ``lengths`` (a study default) or the robot file's, or None."""
    if lengths is not None:
        return check_lengths(lengths, robot.m)
    return getattr(robot, "cable_lengths", None)


def cable_lengths(robot, positions, rotation=None) -> np.ndarray:
    """Cable lengths (n, m) [m] at positions (n, 3) [m]."""
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    p = np.atleast_2d(np.asarray(positions, dtype=float))
    a = robot.base - robot.platform @ R.T
    out = np.empty((len(p), robot.m))
    for i in range(robot.m):  # one cable at a time: no (n, m, 3) temporary
        d = p - a[i]
        out[:, i] = np.sqrt(np.einsum("nk,nk->n", d, d))
    return out


def length_ok(robot, positions, rotation=None, lengths=None) -> np.ndarray:
    """Whether every cable length lies in its range at each position: (n, m) bool."""
    L = length_limits(robot, lengths)
    n = len(np.atleast_2d(positions))
    if L is None:
        return np.ones((n, robot.m), dtype=bool)
    ell = cable_lengths(robot, positions, rotation)
    return (ell >= L[:, 0]) & (ell <= L[:, 1])


def annuli(robot, z: float, rotation=None, lengths=None) -> list[Annulus]:
    """Cross-sections at height z [m] of every cable's length shell (empty list: no limits)."""
    L = length_limits(robot, lengths)
    if L is None:
        return []
    R = as_rotation(np.eye(3) if rotation is None else rotation)
    a = robot.base - robot.platform @ R.T
    dz2 = (float(z) - a[:, 2]) ** 2
    out = []
    for i in range(robot.m):
        lo2, hi2 = L[i, 0] ** 2 - dz2[i], L[i, 1] ** 2 - dz2[i]
        outer = float(np.sqrt(hi2)) if hi2 >= 0 else float("nan")
        inner = float(np.sqrt(lo2)) if lo2 > 0 else 0.0
        out.append(Annulus(i, a[i, :2].copy(), inner, outer))
    return out


# -- exact area of a polygon cut by circles ---------------------------------------------------
def _edges(rings) -> np.ndarray:
    """(E, 2, 2) edges of closed rings (first point not repeated), vertical ones dropped."""
    edges = []
    for ring in rings:
        ring = np.asarray(ring, dtype=float)
        if len(ring) and np.array_equal(ring[0], ring[-1]):
            ring = ring[:-1]
        if len(ring) < 3:
            continue
        edges.append(np.stack([ring, np.roll(ring, -1, axis=0)], axis=1))
    if not edges:
        return np.zeros((0, 2, 2))
    e = np.concatenate(edges)
    return e[e[:, 0, 0] != e[:, 1, 0]]


def _edge_circle_x(edges: np.ndarray, c: np.ndarray, rho: float) -> np.ndarray:
    """Abscissae where the edges cross the circle |p - c| = rho."""
    p, q = edges[:, 0], edges[:, 1]
    d = q - p
    f = p - c
    a = np.einsum("ek,ek->e", d, d)
    b = 2 * np.einsum("ek,ek->e", f, d)
    cc = np.einsum("ek,ek->e", f, f) - rho * rho
    disc = b * b - 4 * a * cc
    ok = disc >= 0
    root = np.sqrt(np.where(ok, disc, 0.0))
    out = []
    for sgn in (-1.0, 1.0):
        t = (-b + sgn * root) / (2 * a)
        sel = ok & (t >= 0) & (t <= 1)
        out.append(p[sel, 0] + t[sel] * d[sel, 0])
    return np.concatenate(out)


def _circle_circle_x(c1, r1, c2, r2) -> list:
    d = float(np.hypot(*(c2 - c1)))
    if d == 0 or d > r1 + r2 or d < abs(r1 - r2):
        return []
    a = (r1 * r1 - r2 * r2 + d * d) / (2 * d)
    h = np.sqrt(max(r1 * r1 - a * a, 0.0))
    m = c1 + a * (c2 - c1) / d
    off = h * np.array([-(c2 - c1)[1], (c2 - c1)[0]]) / d
    return [float((m + off)[0]), float((m - off)[0])]


def _arc_integral(cx: float, rho: float, x0: float, x1: float) -> float:
    """∫_{x0}^{x1} sqrt(rho² - (x - cx)²) dx, the abscissae clipped to the circle."""
    snap = 8 * np.finfo(float).eps * (abs(cx) + rho)  # an extreme c ± rho, rounded, is the extreme

    def G(u):
        u = min(max(u, -rho), rho)
        if rho - abs(u) <= snap:
            u = float(np.copysign(rho, u))
        return 0.5 * (
            u * np.sqrt(max((rho - u) * (rho + u), 0.0)) + rho * rho * np.arcsin(u / rho)
        )

    return G(x1 - cx) - G(x0 - cx)


def limited_area(rings, disks=(), holes=()) -> float:
    """Exact area [m²] of ``polygon ∩ every disk ∖ every hole disk``.

    Parameters
    ----------
    rings : list of (k, 2) arrays [m]
        The polygon's rings (outer boundaries and holes; even-odd rule).
    disks, holes : sequences of (centre (2,), radius) [m]
        Disks the region must lie in, and disks it must avoid.

    Returns
    -------
    float, to rounding: every piece integrated in closed form.
    """
    edges = _edges(rings)
    if not len(edges):
        return 0.0
    disks = [(np.asarray(c, dtype=float), float(r)) for c, r in disks]
    holes = [(np.asarray(c, dtype=float), float(r)) for c, r in holes if r > 0]
    if any(not np.isfinite(r) or r <= 0 for _, r in disks):
        return 0.0
    lo, hi = float(edges[..., 0].min()), float(edges[..., 0].max())
    for c, r in disks:
        lo, hi = max(lo, c[0] - r), min(hi, c[0] + r)
    if hi <= lo:
        return 0.0
    xs = [edges[:, 0, 0]]
    circles = disks + holes
    for k, (c, r) in enumerate(circles):
        xs.append(np.array([c[0] - r, c[0] + r]))
        xs.append(_edge_circle_x(edges, c, r))
        for c2, r2 in circles[k + 1 :]:
            xs.append(np.array(_circle_circle_x(c, r, c2, r2)))
    xs = np.unique(np.clip(np.concatenate(xs), lo, hi))
    xs = xs[(xs >= lo) & (xs <= hi)]
    xs = np.unique(np.concatenate([[lo, hi], xs]))
    p, q = edges[:, 0], edges[:, 1]
    slope = (q[:, 1] - p[:, 1]) / (q[:, 0] - p[:, 0])
    total = 0.0
    for x0, x1 in zip(xs[:-1], xs[1:]):
        if x1 <= x0:
            continue
        xm = 0.5 * (x0 + x1)
        active = np.flatnonzero((p[:, 0] - xm) * (q[:, 0] - xm) < 0)
        if not len(active):
            continue
        y = p[active, 1] + slope[active] * (xm - p[active, 0])
        order = np.argsort(y, kind="stable")
        ys, src = y[order], active[order]
        # intervals as (y_lo, src_lo, y_hi, src_hi); a source is ("e", edge) or ("c", k, sign)
        ivs = [
            (ys[k], ("e", int(src[k])), ys[k + 1], ("e", int(src[k + 1])))
            for k in range(0, len(ys) - 1, 2)
        ]
        for k, (c, r) in enumerate(disks):
            h = np.sqrt(max(r * r - (xm - c[0]) ** 2, 0.0))
            blo, bhi = (c[1] - h, ("c", k, -1.0)), (c[1] + h, ("c", k, 1.0))
            ivs = [
                (max((a, sa), blo, key=lambda t: t[0]) + min((b, sb), bhi, key=lambda t: t[0]))
                for a, sa, b, sb in ivs
            ]
            ivs = [iv for iv in ivs if iv[2] > iv[0]]
        for k, (c, r) in enumerate(holes, start=len(disks)):
            if abs(xm - c[0]) >= r:
                continue
            h = np.sqrt(r * r - (xm - c[0]) ** 2)
            cut_lo, cut_hi = c[1] - h, c[1] + h
            new = []
            for a, sa, b, sb in ivs:
                if cut_lo > a:
                    new.append((a, sa, min(b, cut_lo), sb if b <= cut_lo else ("c", k, -1.0)))
                if cut_hi < b:
                    new.append((max(a, cut_hi), sa if a >= cut_hi else ("c", k, 1.0), b, sb))
            ivs = [iv for iv in new if iv[2] > iv[0]]
        for _, s_lo, _, s_hi in ivs:
            total += _integral(s_hi, x0, x1, p, slope, circles) - _integral(
                s_lo, x0, x1, p, slope, circles
            )
    return float(total)


def _integral(src, x0: float, x1: float, p, slope, circles) -> float:
    """∫ of a boundary's y(x) over [x0, x1]: an edge's line or a circle's upper/lower arc."""
    if src[0] == "e":
        e = src[1]
        xm = 0.5 * (x0 + x1)
        return (p[e, 1] + slope[e] * (xm - p[e, 0])) * (x1 - x0)
    _, k, sign = src
    c, r = circles[k]
    return c[1] * (x1 - x0) + sign * _arc_integral(c[0], r, x0, x1)
