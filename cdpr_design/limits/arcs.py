"""The exact arcs under a cross-section's polygon: each chord's lens, refined where a limit
passes.

A traced cross-section (WCW or WFW) is bounded by exact arcs; the limits cut its polygon
(the arcs' points joined by chords).  Between chord ``a -> b`` and its arc lies a **lens**:
the arc's ``½ ∫ (x dy - y dx)`` minus the chord's.  A chord near which no limit passes
(farther than its length from every limit's boundary) has its whole lens on one side of
every limit: the one of its inner side.  The chords near a limit are halved on their arc
until their lenses are below rounding; then the exact area of any part the limits keep is

    exact - (polygon - kept polygon) - Σ lens of the chords whose inner side is removed.

The removed chords' lenses are summed by runs: consecutive chords on one arc, their lenses
together the arc's integral over the run minus its polyline's.

WCW arcs lie on ``det [l_i ; (R b_i) x l_i] = 0`` for their 6-set: restricted to a line
it is a cubic, fitted on four points and solved by Newton; each chord's lens is
``-|b - a| ∫_0^1 u(t) dt`` with the arc the graph ``a + t (b - a) + u(t) e`` over it
(``e`` the chord's left normal: the region is on the left), by Gauss–Legendre on 20
nodes.  WFW arcs are followed on their term by :func:`~cdpr_design.wfw.follow.project`
and a run is integrated by :func:`~cdpr_design.wfw.area.piece_integrals`, as the WFW's
area is (:func:`~cdpr_design.wfw.area.arc_lenses`, all the runs on one arc at once).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..gauss_legendre import gauss_legendre
from ..section.poly import det
from ..workspace.records import SliceRecord

__all__ = ["ArcRings", "wcw_rings", "wfw_rings", "refine", "removed_lens", "MAX_HALVINGS"]

#: Halvings of a chord near a limit, at most.
MAX_HALVINGS = 60
#: A lens below this fraction of the cross-section's (size²) counts as rounding.
LENS_EPS = 1e-17
#: A run of chords within this fraction of the size of its ends' line is straight.
STRAIGHT_TOL = 1e-12
#: Points a refinement may add to a ring, at most (beyond: the chords left near a limit
#: count in the error bound).
MAX_ADDED = 20_000
#: The inner side of a chord is tested this fraction of its length inside.
INNER_STEP = 1e-6
#: Chebyshev abscissae on [-1, 1] where a 6-set's determinant is sampled along a line.
_CHEB = np.cos((2 * np.arange(4) + 1) * np.pi / 8)
_VANDER_INV = np.linalg.inv(np.vander(_CHEB, 4, increasing=True))
#: Gauss–Legendre on [0, 1], 20 nodes: the WFW area's own rule (``wfw.area.GL20``).
_GL20 = gauss_legendre(20, (0.0, 1.0))


@dataclass
class ArcRings:
    """A cross-section's loops as chords over exact arcs.

    Attributes
    ----------
    rings : list of (k, 2) arrays [m]
        Closed implicitly (chord j from point j to point j + 1), region on the left.
    holes : list of bool
    keys : list of (k,) object arrays
        Per chord: the arc's curve (None for a straight one).
    lens : list of (k,) arrays [m²]
        Per chord: its lens where known (0 on a straight chord, the estimate of a chord
        settled by :func:`refine`), NaN elsewhere (summed by runs: :meth:`lens_sum`).
    exact : float
        The traced area [m²].
    size : float
        The cross-section's size [m] (the rounding scale).
    curve : object
        ``lens(key, pts, offsets)``: the summed lenses (r,) of runs of chords on one arc,
        run k the polyline ``pts[offsets[k]:offsets[k + 1]]``; ``middle(key, a, b)``: the
        points of the arc over chords a -> b (n, 2).
    runs : dict
        The runs' summed lenses computed so far, by (ring, first chord, chords).
    """

    rings: list
    holes: list
    keys: list
    lens: list
    exact: float
    size: float
    curve: object
    runs: dict = field(default_factory=dict)

    def record(self, z: float) -> SliceRecord:
        """A record of the rings (for :func:`~cdpr_design.workspace.records.geometry`)."""
        loops = tuple(
            (p, h, np.array(["chord"] * len(p), dtype=object))
            for p, h in zip(self.rings, self.holes)
        )
        return SliceRecord(0, float(z), self.exact, loops)

    def lens_sum(self, i: int, chosen: np.ndarray) -> float:
        """Σ lens [m²] of the chords ``chosen`` (bool (k,)) of ring i: the known ones, and
        the others by runs (each run computed once)."""
        v, keys, p = self.lens[i], self.keys[i], self.rings[i]
        known = chosen & ~np.isnan(v)
        total = float(np.sum(v[known]))
        runs = [(i, s, n) for s, n in _runs(chosen & np.isnan(v), keys)]
        todo: dict = {}
        for r in runs:
            if r not in self.runs:
                todo.setdefault(keys[r[1]], []).append(r)
        for key, group in todo.items():
            k = len(p)
            pts = np.concatenate([p[(s + np.arange(n + 1)) % k] for _, s, n in group])
            offsets = np.cumsum([0] + [n + 1 for _, _, n in group])
            self.runs.update(zip(group, self.curve.lens(key, pts, offsets)))
        return total + float(sum(self.runs[r] for r in runs))


def _runs(todo: np.ndarray, keys: np.ndarray) -> list:
    """The maximal runs (first chord, chords) of consecutive chords ``todo`` (bool (k,)) on
    one curve ``keys`` (k,) of a closed ring."""
    k = len(todo)
    if not todo.any():
        return []
    same = np.array([keys[j] == keys[j - 1] for j in range(k)], dtype=bool)
    prev = np.roll(todo, 1)
    cont = todo & prev & same  # the chord goes on from the previous one
    starts = np.flatnonzero(todo & ~cont)
    if not len(starts):  # the whole ring, one curve
        return [(0, k)]
    ends = np.flatnonzero(todo & ~np.roll(cont, -1))  # the last chord of each run
    if ends[0] < starts[0]:  # the last run goes on past the ring's first point
        ends = np.roll(ends, -1)
    return [(int(s), int((e - s) % k) + 1) for s, e in zip(starts, ends)]


def _groups(keys) -> dict:
    """The positions (int arrays) of each curve in ``keys`` (None left out)."""
    out: dict = {}
    for j, k in enumerate(keys):
        if k is not None:
            out.setdefault(k, []).append(j)
    return {k: np.array(v) for k, v in out.items()}


def _lenses(curve, keys, a, b) -> np.ndarray:
    """The lenses [m²] of the chords a -> b (n, 2) on ``keys`` (n,) (0 on a straight one)."""
    out = np.zeros(len(a))
    for k, sel in _groups(keys).items():
        pts = np.stack([a[sel], b[sel]], axis=1).reshape(-1, 2)
        out[sel] = curve.lens(k, pts, 2 * np.arange(len(sel) + 1))
    return out


def _build(rings, holes, keys, exact, size, curve) -> ArcRings:
    lens = [np.where([x is None for x in k], 0.0, np.nan) for k in keys]
    return ArcRings(list(rings), list(holes), list(keys), lens, float(exact), float(size), curve)


# -- WCW: the 6-sets' determinants --------------------------------------------------------------
class _WcwCurves:
    """The curves ``det [l_i ; (R b_i) x l_i] = 0`` at height z; a key is (orientation, 6-set)."""

    def __init__(self, robot, z: float, Rs):
        self.robot, self.z, self.Rs = robot, float(z), np.asarray(Rs, dtype=float)

    def values(self, key, pts: np.ndarray) -> np.ndarray:
        o, S = key
        R = self.Rs[o]
        idx = np.array(S) - 1
        rb = self.robot.platform[idx] @ R.T
        p = np.concatenate([pts, np.full(pts.shape[:-1] + (1,), self.z)], axis=-1)
        l = self.robot.base[idx] - rb - p[..., None, :]  # (..., 6, 3)
        M = np.concatenate([l, np.cross(rb, l)], axis=-1)  # rows: columns of W
        return det(M)

    def _on_normal(self, key, base: np.ndarray, e: np.ndarray, w: np.ndarray, u0):
        """u with f(base + u e) = 0 nearest u0: the cubic through four points, Newton."""
        s = w[..., None] * _CHEB  # (..., 4)
        pts = base[..., None, :] + s[..., None] * e[..., None, :]
        f = self.values(key, pts)
        c = np.einsum("ij,...j->...i", _VANDER_INV, f)  # coefficients in s / w
        u = np.asarray(u0, dtype=float) / w
        for _ in range(40):
            val = c[..., 0] + u * (c[..., 1] + u * (c[..., 2] + u * c[..., 3]))
            der = c[..., 1] + u * (2 * c[..., 2] + 3 * u * c[..., 3])
            step = np.where(der != 0, val / np.where(der != 0, der, 1.0), 0.0)
            u = u - step
            if np.all(np.abs(step) <= 1e-15):
                break
        return u * w

    def lens(self, key, pts: np.ndarray, offsets: np.ndarray) -> np.ndarray:
        j = np.concatenate([np.arange(u, v - 1) for u, v in zip(offsets[:-1], offsets[1:])])
        a, b = pts[j], pts[j + 1]
        d = b - a
        h = np.hypot(d[:, 0], d[:, 1])
        e = np.column_stack([-d[:, 1], d[:, 0]]) / np.where(h > 0, h, 1.0)[:, None]
        t, wts = _GL20
        base = a[:, None, :] + t[None, :, None] * d[:, None, :]
        u = self._on_normal(
            key,
            base,
            np.broadcast_to(e[:, None, :], base.shape),
            np.broadcast_to(0.5 * h[:, None], base.shape[:-1]),
            0.0,
        )
        chords = np.where(h > 0, -h * (u @ wts), 0.0)
        return np.add.reduceat(chords, offsets[:-1] - np.arange(len(offsets) - 1))

    def middle(self, key, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        d = b - a
        h = np.hypot(d[:, 0], d[:, 1])
        e = np.column_stack([-d[:, 1], d[:, 0]]) / np.where(h > 0, h, 1.0)[:, None]
        mid = 0.5 * (a + b)
        u = self._on_normal(key, mid, e, 0.5 * h, 0.0)
        return mid + u[:, None] * e


def _wcw_key(label: str, n_rot: int):
    if label in ("bound", "chord", "set") or not label:
        return None
    six, _, o = label.partition("@")
    return (int(o) if o else 0, tuple(int(c) for c in six.split("-")))


def wcw_rings(robot, section, Rs) -> ArcRings:
    """The chords of a WCW cross-section (a :class:`~cdpr_design.section.Slice` or its record)
    over its arcs; ``Rs`` (n, 3, 3) the orientations its labels number."""
    from ..workspace.records import record

    rec = (
        section if isinstance(section, SliceRecord) else record(0 if len(Rs) == 1 else -1, section)
    )
    allp = np.concatenate([p for p, _, _ in rec.loops if len(p)] or [np.zeros((1, 2))])
    size = float(np.ptp(allp, axis=0).max()) or 1.0
    rings, holes, keys = [], [], []
    for pts, hole, labels in rec.loops:
        if len(pts) < 3:
            continue
        pts = np.asarray(pts, dtype=float)
        k = np.empty(len(labels), dtype=object)
        k[:] = [_wcw_key(str(x), len(Rs)) for x in labels]
        _straight_runs(pts, k, STRAIGHT_TOL * size)
        rings.append(pts)
        holes.append(bool(hole))
        keys.append(k)
    return _build(rings, holes, keys, rec.area, size, _WcwCurves(robot, rec.z, Rs))


def _straight_runs(pts: np.ndarray, keys: np.ndarray, tol: float) -> None:
    """Mark straight the runs of chords on one curve whose points lie within ``tol`` [m] of
    the line through the run's ends (a line component: its lens is 0, and its 6-set's
    determinant can vanish there to second order, where Newton is inaccurate)."""
    n = len(keys)
    start = 0
    while start < n:
        end = start
        while end + 1 < n and keys[end + 1] == keys[start]:
            end += 1
        if keys[start] is not None:
            run = pts[np.arange(start, end + 2) % len(pts)]
            d = run[-1] - run[0]
            h = float(np.hypot(*d))
            off = np.abs((run - run[0]) @ np.array([-d[1], d[0]])) / h if h > 0 else [np.inf]
            if np.max(off) <= tol:
                keys[start : end + 1] = None
        start = end + 1


# -- WFW: the terms ----------------------------------------------------------------------------
class _WfwCurves:
    """The terms of a WFW cross-section; a key is (term, pattern bytes, loop, arc): the
    numbers keep a run on one traced arc."""

    def __init__(self, plane):
        self.plane = plane

    def lens(self, key, pts: np.ndarray, offsets: np.ndarray) -> np.ndarray:
        from ..wfw.area import GL10, GL20, arc_lenses
        from ..wfw.trace import AREA_TOL

        P = self.plane
        out = np.empty(len(offsets) - 1)
        arc_lenses(
            P.P,
            P.sc,
            key[0],
            np.frombuffer(key[1], dtype=np.int8).copy(),
            np.ascontiguousarray(pts, dtype=float),
            np.ascontiguousarray(offsets, dtype=np.int64),
            AREA_TOL * P.size,
            GL10[0],
            GL10[1],
            GL20[0],
            GL20[1],
            out,
        )
        return out

    def middle(self, key, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        from ..wfw.follow import project_middles

        P = self.plane
        out = np.empty((len(a), 2))
        project_middles(
            P.P,
            P.sc,
            key[0],
            np.frombuffer(key[1], dtype=np.int8).copy(),
            np.ascontiguousarray(a, dtype=float),
            np.ascontiguousarray(b, dtype=float),
            out,
        )
        return out


def wfw_rings(sl) -> ArcRings:
    """The chords of an exact WFW cross-section (``method="arcs"``) over its arcs."""
    plane = sl.context
    rings, holes, keys = [], [], []
    for lp in sl.loops:
        pts, ks = [], []
        for n, arc in enumerate(lp.arcs):
            pts.append(arc.points[:-1])
            if arc.kind == "bound":
                key = None
            else:
                pat = np.array(list(arc.signs) + [arc.side * v for v in arc.vertex], np.int8)
                key = (int(arc.term), pat.tobytes(), len(keys), n)
            ks += [key] * (len(arc.points) - 1)
        p = np.concatenate(pts) if pts else np.zeros((0, 2))
        if len(p) < 3:
            continue
        rings.append(p)
        holes.append(bool(lp.hole))
        k = np.empty(len(ks), dtype=object)
        k[:] = ks
        keys.append(k)
    return _build(rings, holes, keys, sl.area, plane.size, _WfwCurves(plane))


# -- refinement and attribution -----------------------------------------------------------------
def _chords(ar: ArcRings, i: int):
    p = ar.rings[i]
    return p, np.roll(p, -1, axis=0)


def refine(ar: ArcRings, near) -> tuple[ArcRings, float]:
    """Halve the chords for which ``near(middles (n, 2), lengths (n,))`` holds on their arcs
    until their lenses are below rounding (``LENS_EPS`` of the size squared, estimated by the
    parabola through the arc's middle, ``-2/3 h u_mid``: such a chord keeps that estimate as
    its lens); returns the refined rings and the summed magnitude of the lenses of the chords
    near a limit [m²] (what attributing them can leave)."""
    eps = LENS_EPS * ar.size * ar.size
    out = ArcRings(
        list(ar.rings),
        list(ar.holes),
        list(ar.keys),
        [v.copy() for v in ar.lens],
        ar.exact,
        ar.size,
        ar.curve,
    )
    rings, keys, lens = out.rings, out.keys, out.lens
    left = 0.0
    for i in range(len(rings)):
        # the chords to test: at first every one of unknown lens, then the halves of those
        # just halved (the others are as they were: no nearer a limit than they were)
        cand = np.flatnonzero(np.isnan(lens[i]))
        for it in range(MAX_HALVINGS + 1):
            p = rings[i]
            q = np.roll(p, -1, axis=0)
            h = np.zeros(len(p))
            h[cand] = np.hypot(*(q[cand] - p[cand]).T)
            idx = cand[near(0.5 * (p[cand] + q[cand]), h[cand])]
            if not len(idx):
                break
            mids = np.empty((len(idx), 2))
            for k, sel in _groups(keys[i][idx]).items():
                mids[sel] = ar.curve.middle(k, p[idx[sel]], q[idx[sel]])
            d = q[idx] - p[idx]
            u = np.einsum(
                "nk,nk->n", mids - 0.5 * (p[idx] + q[idx]), np.column_stack([-d[:, 1], d[:, 0]])
            )
            est = -2.0 / 3.0 * u  # -2/3 h u_mid, u scaled by h above
            added = len(rings[i]) - len(ar.rings[i])
            # settled: below rounding, out of halvings or points, or no point of the arc near
            # the chord's middle (|u| beyond half the chord)
            failed = ~(np.abs(u) <= 0.5 * h[idx] ** 2)
            small = (
                (np.abs(est) <= eps)
                | (it == MAX_HALVINGS)
                | (added + len(idx) > MAX_ADDED)
                | failed
            )
            if np.any(failed):  # its lens on the arc if it can be had, else the triangle bound
                j = idx[failed]
                v = _lenses(ar.curve, list(keys[i][j]), p[j], q[j])
                est[failed] = np.where(np.isfinite(v), v, 0.0)
                left += float(np.sum(np.where(np.isfinite(v), 0.0, 0.25 * h[j] ** 2)))
            lens[i][idx[small]] = est[small]
            left += float(np.sum(np.abs(est[small])))
            big = idx[~small]
            if not len(big):
                break
            rings[i] = np.insert(p, big + 1, mids[~small], axis=0)
            keys[i] = np.insert(keys[i], big + 1, keys[i][big])
            lens[i] = np.insert(lens[i], big + 1, np.nan)
            first = big + np.arange(len(big))  # where each halved chord's first half now is
            cand = np.stack([first, first + 1], axis=1).ravel()
    return out, left


def removed_lens(ar: ArcRings, kept, extra=None) -> float:
    """Σ lens [m²] of the chords whose inner side is not in the shapely geometry ``kept`` (or
    fails ``extra(points (n, 2)) -> bool``)."""
    import shapely

    total = 0.0
    for i, p in enumerate(ar.rings):
        q = np.roll(p, -1, axis=0)
        d = q - p
        inner = 0.5 * (p + q) + INNER_STEP * np.column_stack([-d[:, 1], d[:, 0]])
        ok = (
            shapely.contains_xy(kept, inner[:, 0], inner[:, 1])
            if not kept.is_empty
            else np.zeros(len(p), dtype=bool)
        )
        if extra is not None:
            ok &= extra(inner)
        total += ar.lens_sum(i, ~ok)
    return total
