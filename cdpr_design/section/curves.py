"""Step 1: the curves f_S(x, y) = 0 of the 6-sets S, factored into distinct components.

``f_S`` is the determinant of the six unnormalised columns ``[l_i ; (R b_i) x l_i]``,
i in S, at ``p = (x, y, z0)``: a polynomial of degree <= 3 (GUIDE §4).  We work in
local coordinates ``(u, v)``: ``(x, y) = centre + scale * Q(angle) (u, v)`` with the
frame centred, scaled to ~1 and turned by a generic angle so that no component is
vertical and distinct special points have distinct u (the arrangement sweeps in u).

Coefficients are fitted exactly (least squares on 16 Chebyshev nodes; the residual
checks the degree bound).  Each curve is split into irreducible components: its real
line factors are found exactly (the asymptotic directions of the top-degree form and
the vanishing of the restriction), the quotient is an irreducible conic or cubic.
Components shared by several curves are merged: each carries every 6-set it belongs to.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

from . import poly

__all__ = ["SliceFrame", "Component", "curve_coefficients", "factor", "components"]

#: A determinant below this fraction of the Hadamard bound (product of column norms) at
#: every node is treated as identically zero on the plane.
ZERO_CURVE_TOL = 1e-10
#: A restriction g_j(s0) below this (coefficients normalised to max 1) vanishes.
FACTOR_TOL = 1e-8
#: Components whose normalised coefficients differ by less than this are the same.
SAME_TOL = 1e-7


@dataclass(frozen=True)
class SliceFrame:
    """Local coordinates of a slice: world ``(x, y) = centre + scale * Q (u, v)``."""

    centre: np.ndarray  # (2,) [m]
    scale: float  # [m]
    angle: float  # [rad]
    z: float  # [m]

    @property
    def Q(self) -> np.ndarray:
        c, s = np.cos(self.angle), np.sin(self.angle)
        return np.array([[c, -s], [s, c]])

    def to_world(self, uv) -> np.ndarray:
        """(..., 2) local -> (..., 2) world [m]."""
        return self.centre + self.scale * np.asarray(uv) @ self.Q.T

    def to_local(self, xy) -> np.ndarray:
        """(..., 2) world [m] -> (..., 2) local."""
        return (np.asarray(xy) - self.centre) @ self.Q / self.scale

    def to_world3(self, uv) -> np.ndarray:
        """(n, 2) local -> (n, 3) world positions on the plane z [m]."""
        xy = self.to_world(uv).reshape(-1, 2)
        return np.column_stack([xy, np.full(len(xy), self.z)])


@dataclass
class Component:
    """An irreducible real component (line, conic or cubic) in local coordinates."""

    C: np.ndarray  # (4, 4), normalised
    degree: int
    sets: list  # 6-sets (tuples of 0-based cable indices) whose curve contains it
    bound: bool = False  # a side of the bounding box, not a curve

    @property
    def kind(self) -> str:
        if self.bound:
            return "bound"
        return {1: "line", 2: "conic", 3: "cubic"}.get(self.degree, "point")


def curve_coefficients(robot, rotation: np.ndarray, frame: SliceFrame) -> tuple[list, np.ndarray, np.ndarray, np.ndarray]:
    """Coefficients of every f_S in local coordinates.

    Returns
    -------
    sets : list of tuple, length C(m, 6)
    C : ndarray, shape (C(m,6), 4, 4)
        Normalised coefficients (rows of zero curves left as zeros).
    zero : ndarray of bool
        f_S vanishes identically on the plane.
    residual : ndarray
        Relative fit residual (~1e-15 when the degree bound holds).
    """
    nodes = poly.sample_nodes()
    p = frame.to_world3(nodes)  # (k, 3)
    rb = robot.platform @ rotation.T  # (m, 3)
    l = robot.base[None] - p[:, None, :] - rb[None]  # (k, m, 3)
    lp = robot.platform_scale
    cols = np.concatenate([l / frame.scale, np.cross(rb[None], l) / (frame.scale * lp)], axis=2)  # (k, m, 6)
    norms = np.linalg.norm(cols, axis=2)  # (k, m)
    sets = list(combinations(range(robot.m), 6))
    S = np.array(sets)
    M = np.swapaxes(cols[:, S, :], -1, -2)  # (k, nS, 6, 6)
    dets = np.linalg.det(M).T  # (nS, k)
    hadamard = np.prod(norms[:, S], axis=2).T  # (nS, k)
    zero = np.all(np.abs(dets) <= ZERO_CURVE_TOL * hadamard, axis=1)
    C, residual = poly.fit(nodes, dets)
    out = np.zeros_like(C)
    for i in np.flatnonzero(~zero):
        out[i] = poly.normalise(C[i])
    return sets, out, zero, residual


def _restrict(C: np.ndarray, origin, direction) -> np.ndarray:
    """Coefficients G[i, j] of g(s, t) = f(origin + s n + t d), n = d turned by +90°."""
    d = np.asarray(direction, float)
    n = np.array([-d[1], d[0]])
    nodes = poly.sample_nodes(1.0)
    pts = origin + nodes[:, :1] * n + nodes[:, 1:] * d
    G, _ = poly.fit(nodes, poly.evaluate(C, pts[:, 0], pts[:, 1]))
    return G


def _line(n, s0) -> np.ndarray:
    """The line n . (u, v) = s0 as a (4, 4) polynomial, normalised."""
    L = np.zeros((4, 4))
    L[0, 0], L[1, 0], L[0, 1] = -s0, n[0], n[1]
    return poly.normalise(L)


def _line_factor(C: np.ndarray, d: int):
    """One real line dividing C (degree d >= 1), or None."""
    top = np.array([C[d - j, j] for j in range(d + 1)])  # f_d(1, t) = sum top[j] t^j
    dirs = []
    if abs(top[d]) < FACTOR_TOL:
        dirs.append(np.array([0.0, 1.0]))
    tr = top[: int(np.max(np.nonzero(np.abs(top) >= FACTOR_TOL)[0], initial=0)) + 1]
    if len(tr) > 1:
        for t in np.roots(tr[::-1]):
            if abs(t.imag) < 1e-7 * (1 + abs(t)):
                v = np.array([1.0, t.real])
                dirs.append(v / np.linalg.norm(v))
    for dvec in dirs:
        G = _restrict(C, np.zeros(2), dvec)  # g(s, t): s across the direction, t along
        gmax = np.abs(G).max()
        cand = None
        for j in range(d - 1, -1, -1):
            gj = G[:, j] / gmax
            if np.all(np.abs(gj) < FACTOR_TOL):
                continue
            deg = int(np.max(np.nonzero(np.abs(gj) >= FACTOR_TOL)[0]))
            if deg == 0:
                break
            cand = [r.real for r in np.roots(gj[: deg + 1][::-1]) if abs(r.imag) < 1e-6 * (1 + abs(r))]
            break
        for s0 in cand or []:
            # polish s0 on the sum of squares of the restriction's coefficients
            for _ in range(3):
                vals = np.array([np.polyval(G[::-1, j], s0) for j in range(4)])
                ders = np.array([np.polyval(np.polyder(G[::-1, j]), s0) for j in range(4)])
                den = ders @ ders
                if den == 0:
                    break
                s0 -= (vals @ ders) / den
            vals = np.array([np.polyval(G[::-1, j], s0) for j in range(4)]) / gmax
            if np.all(np.abs(vals) < FACTOR_TOL * 10):
                n = np.array([-dvec[1], dvec[0]])
                return _line(n, s0)
    return None


def _divide(C: np.ndarray, L: np.ndarray) -> np.ndarray:
    """Quotient of C by the line L (exact division assumed), by fitting values f / l."""
    nodes = poly.sample_nodes(1.37)
    lv = poly.evaluate(L, nodes[:, 0], nodes[:, 1])
    keep = np.abs(lv) > 0.05 * np.abs(lv).max()
    Q, _ = poly.fit(nodes[keep], poly.evaluate(C, nodes[keep, 0], nodes[keep, 1]) / lv[keep])
    return Q


def factor(C: np.ndarray) -> list[np.ndarray]:
    """Irreducible real factors (normalised, degree >= 1) of a polynomial of degree <= 3.

    Real lines are split off; what remains (degree 2 or 3 with no real line factor)
    is irreducible over the reals as a curve.  Constant factors are dropped.
    """
    out = []
    C = poly.normalise(C)
    while True:
        d = poly.degree(C, FACTOR_TOL)
        if d <= 0:
            return out
        if d == 1:
            out.append(poly.normalise(_clean(C)))
            return out
        L = _line_factor(C, d)
        if L is None:
            out.append(poly.normalise(_clean(C)))
            return out
        out.append(L)
        C = poly.normalise(_divide(C, L))


def _clean(C: np.ndarray) -> np.ndarray:
    C = C.copy()
    C[np.abs(C) < 1e-14 * np.abs(C).max()] = 0.0
    return C


def _canonical(C: np.ndarray) -> np.ndarray:
    return poly.normalise(C).ravel()


def components(sets: list, C: np.ndarray, zero: np.ndarray) -> list[Component]:
    """Distinct irreducible components of all non-zero curves, with their 6-sets."""
    found: list[Component] = []
    keys: list[np.ndarray] = []
    for S, Ci, z in zip(sets, C, zero):
        if z:
            continue
        for F in factor(Ci):
            key = _canonical(F)
            match = None
            if keys:
                diff = np.abs(np.array(keys) - key).max(axis=1)
                j = int(np.argmin(diff))
                if diff[j] < SAME_TOL:
                    match = j
            if match is None:
                keys.append(key)
                found.append(Component(C=poly.normalise(F), degree=poly.degree(F, FACTOR_TOL), sets=[S]))
            elif S not in found[match].sets:
                found[match].sets.append(S)
    return found
