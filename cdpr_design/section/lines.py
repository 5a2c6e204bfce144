"""The arrangement along lines: every component's real roots on a line, and the box.

On a line u = const (or v = const) the arrangement is exact: the real roots of the
components in the box split the line into intervals, each inside or outside the WCW as
its middle is.  :func:`line_roots` finds those roots, :class:`Box` tells which points lie
in the traced box, and :func:`prune_components` keeps the components that carry the
boundary on some line (the candidate curves of :mod:`.candidates`).
"""

from __future__ import annotations

import numpy as np

from . import kernels, poly

__all__ = ["Box", "line_roots", "prune_components", "REAL_TOL"]

#: Roots with |imag| below this (local units) are real at a slab's middle.
REAL_TOL = 1e-7


def prune_components(
    comps,
    degrees,
    u,
    inside_box,
    classify,
    v=(),
    u_window=None,
    v_window=None,
    inside_points: list | None = None,
    owners=None,
) -> np.ndarray:
    """Components that carry the boundary on at least one line u = u_k or v = v_k.

    Along each line the arrangement is exact: the real roots of every component in the
    box (and in the line's window, (k, 2) bounds on v along u = u_k, or on u along
    v = v_k, when given) split the line into intervals, each classified at its middle.
    A component is kept when one of its roots separates an inside interval from an
    outside one.
    Bounds are always kept.  Lines of both directions are used: an arc nearly parallel
    to one family still crosses the other.  A boundary arc that no line crosses is
    missed; ``trace_slice`` adds lines beside the boundary vertices it finds and checks
    that the loops close, and ``prune=False`` is the exhaustive reference.
    ``owners`` ((n, 2) int: orientation and 6-set index of each component's one curve,
    -1 for a bound) lets ``classify.along_lines`` update the signs root by root.
    """
    keep = np.array([c.bound for c in comps])
    Call = np.array([c.C for c in comps])
    for transpose, lines, window in (
        (False, np.asarray(u, dtype=float), u_window),
        (True, np.asarray(v, dtype=float), v_window),
    ):
        if lines.size == 0:
            continue
        s, c, w = line_roots(Call, lines, transpose, inside_box, window)
        if not len(s):
            continue
        lo = np.flatnonzero(s[1:] == s[:-1])
        mw = (w[lo] + w[lo + 1]) / 2
        mid = np.column_stack([mw, lines[s[lo]]] if transpose else [lines[s[lo]], mw])
        inside = np.zeros(len(lo), dtype=bool)
        in_box = inside_box(mid, 0.0)
        if owners is not None and len(lo):  # neighbouring middles differ by the root between them
            first = np.r_[True, np.diff(lo) != 1]
            owner = owners[c[lo]]
            inside = in_box & classify.along_lines(mid, first, owner[:, 0], owner[:, 1])
        elif in_box.any():
            inside[in_box] = classify(mid[in_box])
        if inside_points is not None:
            inside_points.append(mid[inside])
        below = np.zeros(len(w), dtype=bool)
        above = np.zeros(len(w), dtype=bool)
        above[lo] = inside
        below[lo + 1] = inside
        split = below != above
        if (
            window is not None
        ):  # a window's end is not outside: its first and last roots tell nothing
            first = np.r_[True, s[1:] != s[:-1]]
            split &= ~first & ~np.r_[first[1:], True]
        keep[np.unique(c[split])] = True
    return keep


def line_roots(
    C, lines, transpose: bool, inside_box: "Box", window=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The real roots of the components ``C`` (n, 4, 4) on the lines u = lines[k] (v =
    lines[k] when ``transpose``) in the box (pad 1e-9), and in ``window`` ((k, 2) bounds
    on the other coordinate) when given: line index, component index and the other
    coordinate, sorted by line, then by that coordinate (ties by degree, then component)."""
    C = np.swapaxes(C, 1, 2) if transpose else C  # roots in u at fixed v
    deg = poly.degrees_in_v(C, 1e-12)
    lines = np.asarray(lines, dtype=float)
    if window is None:
        window = np.tile([-np.inf, np.inf], (len(lines), 1))
    if kernels.COMPILED:
        return kernels.line_roots(
            np.ascontiguousarray(C, dtype=float),
            deg.astype(np.int64),
            np.ascontiguousarray(lines),
            bool(transpose),
            inside_box.normals,
            inside_box.offsets,
            inside_box.floor(1e-9),
            np.ascontiguousarray(window[:, 0], dtype=float),
            np.ascontiguousarray(window[:, 1], dtype=float),
            REAL_TOL,
        )
    x = lines[:, None]
    parts = []
    for d in np.unique(deg[deg >= 1]):
        cs = np.flatnonzero(deg == d)
        Cd = C[cs][:, None, :, :]  # (nc, 1, 4 [i], 4 [j]); the sum over i in a fixed order
        coef = (
            Cd[..., 0, :]
            + Cd[..., 1, :] * x
            + Cd[..., 2, :] * (x * x)
            + Cd[..., 3, :] * (x * x * x)
        )
        r = poly.roots_from_coefficients(coef, int(d))
        ci, s_idx, r_idx = np.nonzero(np.isfinite(r) & (np.abs(r.imag) < REAL_TOL))
        w = r[ci, s_idx, r_idx].real
        pts = np.column_stack([w, lines[s_idx]] if transpose else [lines[s_idx], w])
        ok = inside_box(pts, 1e-9) & (w >= window[s_idx, 0]) & (w <= window[s_idx, 1])
        parts.append((s_idx[ok], cs[ci[ok]], w[ok]))
    if not parts:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp), np.zeros(0)
    s, c, w = (np.concatenate(x) for x in zip(*parts))
    order = np.lexsort((w, s))
    return s[order], c[order], w[order]


class Box:
    """The traced box in local coordinates, a rectangle given by its corners (4, 2),
    counter-clockwise: ``box(pts, pad)`` tells which points (n, 2) lie in it grown by
    ``pad`` (local units; negative shrinks it)."""

    def __init__(self, corners):
        corners = np.asarray(corners, dtype=float)
        self.corners = corners
        edges = np.roll(corners, -1, axis=0) - corners
        self.normals = np.ascontiguousarray(
            np.column_stack([-edges[:, 1], edges[:, 0]])
        )  # inward (left) normals
        self.offsets = np.einsum("kj,kj->k", self.normals, corners)
        self._length = np.hypot(self.normals[:, 0], self.normals[:, 1])

    def floor(self, pad: float) -> np.ndarray:
        """The least ``normals . p - offsets`` of a point in the box grown by ``pad``."""
        return -pad * self._length

    def __call__(self, pts, pad: float) -> np.ndarray:
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        if kernels.COMPILED:
            return kernels.box_contains(
                np.ascontiguousarray(pts), self.normals, self.offsets, self.floor(pad)
            )
        return np.all(poly.matvec(pts, self.normals) - self.offsets >= self.floor(pad), axis=1)
