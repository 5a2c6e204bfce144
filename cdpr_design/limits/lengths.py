"""Cable length limits, exact.

Cable i has length ``|A_i - p - R b_i| = |p - a_i|`` with ``a_i = A_i - R b_i``: a range
``[L_min, L_max]`` keeps p in a spherical shell about ``a_i``, whose cross-section at
height z is the annulus of centre ``a_i``'s (x, y) and radii
``sqrt(L² - (z - a_iz)²)`` (no inner circle where ``|z - a_iz| >= L_min``, nothing where
``|z - a_iz| > L_max``).

:func:`limited_area` computes the area of a polygonal region intersected with disks
and minus disks **exactly** (closed forms, no polygonised circles): Green's theorem on the
region's boundary, the polygon's edges and the circles split where they meet, each piece
kept by a test of its middle and integrated in closed form (a segment's shoelace term, an
arc's ``½ ∫ (x dy - y dx)``), all edges at once (numpy).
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
def _oriented_edges(rings) -> np.ndarray:
    """(E, 2, 2) edges of closed rings (first point not repeated), each ring turned so that the
    region (even-odd rule) lies on its left: counter-clockwise at even nesting depth."""
    rings = [np.asarray(r, dtype=float) for r in rings]
    rings = [r[:-1] if len(r) and np.array_equal(r[0], r[-1]) else r for r in rings]
    rings = [r for r in rings if len(r) >= 3]
    if not rings:
        return np.zeros((0, 2, 2))
    edges = [np.stack([r, np.roll(r, -1, axis=0)], axis=1) for r in rings]
    out = []
    for k, (r, e) in enumerate(zip(rings, edges)):
        others = [edges[j] for j in range(len(rings)) if j != k]
        depth = int(_inside(np.concatenate(others), r[:1])[0]) if others else 0
        signed = 0.5 * float(np.sum(e[:, 0, 0] * e[:, 1, 1] - e[:, 1, 0] * e[:, 0, 1]))
        out.append(e if (signed > 0) == (depth == 0) else e[::-1, ::-1])
    return np.concatenate(out)


def _inside(edges: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Even-odd point-in-polygon (crossings of a ray towards +x): (n,) bool."""
    p, q = edges[None, :, 0], edges[None, :, 1]
    x, y = pts[:, None, 0], pts[:, None, 1]
    spans = (p[..., 1] > y) != (q[..., 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = p[..., 0] + (y - p[..., 1]) * (q[..., 0] - p[..., 0]) / (q[..., 1] - p[..., 1])
    return (np.count_nonzero(spans & (x < xc), axis=1) % 2).astype(bool)


def _edge_roots(edges: np.ndarray, c: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Parameters t in [0, 1] (E, C, 2) where edge p + t (q - p) meets circle |x - c| = r
    (NaN: no meeting)."""
    p, d = edges[:, None, 0], edges[:, None, 1] - edges[:, None, 0]
    f = p - c[None]
    a = np.einsum("eck,eck->ec", d, d)
    b = np.einsum("eck,eck->ec", f, d)
    cc = np.einsum("eck,eck->ec", f, f) - r[None] ** 2
    disc = b * b - a * cc
    root = np.sqrt(np.where(disc >= 0, disc, np.nan))
    t = np.stack([(-b - root) / a, (-b + root) / a], axis=-1)
    return np.where((t >= 0) & (t <= 1), t, np.nan)


def _circle_meets(C: np.ndarray, r: np.ndarray) -> list:
    """Per circle k of ``|x - C[k]| = r[k]`` (n, 2), (n,): the (2 p, 2) points where it meets
    the others, two per circle it meets, the others in order."""
    v = C[None, :] - C[:, None]  # (k, j): C[j] - C[k]
    d = np.hypot(v[..., 0], v[..., 1])
    r1, r2 = r[:, None], r[None, :]
    meet = (d != 0) & ~(d > r1 + r2) & ~(d < np.abs(r1 - r2))
    with np.errstate(divide="ignore", invalid="ignore"):
        a = (r1 * r1 - r2 * r2 + d * d) / (2 * d)
        h = np.sqrt(np.maximum(r1 * r1 - a * a, 0.0))
        m = C[:, None] + a[..., None] * v / d[..., None]
        off = h[..., None] * np.stack([-v[..., 1], v[..., 0]], axis=-1) / d[..., None]
    pts = np.stack([m + off, m - off], axis=2)  # (k, j, 2, 2)
    return [pts[k][meet[k]].reshape(-1, 2) for k in range(len(C))]


def _kept(pts: np.ndarray, c: np.ndarray, r: np.ndarray, sign: np.ndarray, skip=None):
    """Whether points (n, 2) lie in every disk (sign +1) and outside every hole (sign -1)."""
    if not len(c):
        return np.ones(len(pts), dtype=bool)
    d = np.hypot(pts[:, None, 0] - c[None, :, 0], pts[:, None, 1] - c[None, :, 1])
    ok = np.where(sign[None] > 0, d < r[None], d > r[None])
    if skip is not None:
        ok[:, skip] = True
    return np.all(ok, axis=1)


def limited_area(rings, disks=(), holes=()) -> float:
    """Exact area [m²] of ``polygon ∩ every disk ∖ every hole disk``.

    Green's theorem on the region's boundary, ``A = ½ ∮ (x dy - y dx)``: the polygon's edges
    split where they meet the circles, the circles split where they meet the edges and each
    other; a piece counts when its middle lies in every disk, outside every hole and (a
    circle's) in the polygon, a segment by its closed form, an arc by
    ``½ [r² Δθ + r (cx Δsin θ - cy Δcos θ)]`` (reversed on holes), in coordinates about the
    polygon's first vertex.

    Parameters
    ----------
    rings : list of (k, 2) arrays [m]
        The polygon's rings (outer boundaries and holes, not crossing; even-odd rule).
    disks, holes : sequences of (centre (2,), radius) [m]
        Disks the region must lie in, and disks it must avoid.

    Returns
    -------
    float, to rounding: every piece integrated in closed form.
    """
    edges = _oriented_edges(rings)
    if not len(edges):
        return 0.0
    disks = [(np.asarray(c, dtype=float), float(r)) for c, r in disks]
    if any(not np.isfinite(r) or r <= 0 for _, r in disks):
        return 0.0
    holes = [(np.asarray(c, dtype=float), float(r)) for c, r in holes if r > 0]
    if any(np.array_equal(c, ch) and rh >= r for c, r in disks for ch, rh in holes):
        return 0.0  # a hole covering a disk about the same centre
    ref = edges[0, 0].copy()
    edges = edges - ref
    # one copy of each circle (a repeated disk or hole cuts nothing more)
    circles = list(dict.fromkeys((tuple(c - ref), r, 1.0) for c, r in disks))
    circles += list(dict.fromkeys((tuple(c - ref), r, -1.0) for c, r in holes))
    C = np.array([c for c, _, _ in circles]).reshape(-1, 2)
    Rad = np.array([r for _, r, _ in circles])
    S = np.array([s for _, _, s in circles])
    total = 0.0
    # polygon edges
    p, d = edges[:, 0], edges[:, 1] - edges[:, 0]
    T = _edge_roots(edges, C, Rad).reshape(len(edges), -1) if len(C) else np.zeros((len(edges), 0))
    cut = np.any(np.isfinite(T), axis=1)
    whole = ~cut
    if np.any(whole):
        mid = p[whole] + 0.5 * d[whole]
        keep = _kept(mid, C, Rad, S)
        e = edges[whole][keep]
        total += 0.5 * float(np.sum(e[:, 0, 0] * e[:, 1, 1] - e[:, 1, 0] * e[:, 0, 1]))
    if np.any(cut):
        n_cut = int(cut.sum())
        Tc = np.sort(np.concatenate([np.zeros((n_cut, 1)), T[cut], np.ones((n_cut, 1))], 1))
        t0, t1 = Tc[:, :-1], Tc[:, 1:]
        ok = np.isfinite(t1) & (t1 > t0)
        pc, dc = p[cut][:, None], d[cut][:, None]
        a, b = pc + t0[..., None] * dc, pc + t1[..., None] * dc
        mid = 0.5 * (a + b)
        keep = ok & _kept(mid.reshape(-1, 2), C, Rad, S).reshape(ok.shape)
        total += 0.5 * float(np.sum((a[..., 0] * b[..., 1] - b[..., 0] * a[..., 1])[keep]))
    # circle arcs
    meets = _circle_meets(C, Rad)
    for k in range(len(C)):
        c, r, s = C[k], Rad[k], S[k]
        tk = T[:, 2 * k : 2 * k + 2]
        sel = np.isfinite(tk)
        e_idx = np.nonzero(sel)[0]
        pts = np.concatenate([p[e_idx] + tk[sel][:, None] * d[e_idx], meets[k]])
        if len(pts):
            th = np.sort(np.arctan2(pts[:, 1] - c[1], pts[:, 0] - c[0]))
            th0, th1 = th, np.append(th[1:], th[0] + 2 * np.pi)
        else:
            th0, th1 = np.array([0.0]), np.array([2 * np.pi])
        ok = th1 > th0
        tm = 0.5 * (th0 + th1)
        mid = c + r * np.column_stack([np.cos(tm), np.sin(tm)])
        keep = ok & _kept(mid, C, Rad, S, skip=k) & _inside(edges, mid)
        if not np.any(keep):
            continue
        a0, a1 = th0[keep], th1[keep]
        arc = r * r * (a1 - a0) + r * (
            c[0] * (np.sin(a1) - np.sin(a0)) - c[1] * (np.cos(a1) - np.cos(a0))
        )
        total += 0.5 * s * float(np.sum(arc))
    return float(total)
