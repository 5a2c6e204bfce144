"""Step 1: the curves f_S(x, y) = 0 of the 6-sets S, factored into distinct components.

``f_S`` is the determinant of the six unnormalised columns ``[l_i ; (R b_i) x l_i]``,
i in S, at ``p = (x, y, z0)``: a polynomial of degree <= 3 that vanishes where those
six columns are linearly dependent.  The boundary of the WCW lies on the union of these
curves (there a column crosses the hyperplane of five others).  We work in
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

import math

import numpy as np

from . import kernels, poly
from .lines import line_roots
from .minors import ZERO_TOL as ZERO_CURVE_TOL
from .minors import minors, set_values
from .types import Component, SliceFrame

__all__ = [
    "SliceFrame",
    "Component",
    "curve_coefficients",
    "factor",
    "components",
    "no_zero_in_box",
    "containing",
    "few_components",
]

#: Local coordinates of the traced box lie within this of the origin (the box, turned by
#: the frame's angle, has half-size <= 1): a component with no zero there is dropped.
BOX_HALF_WIDTH = 2.0**0.5
#: A restriction g_j(s0) below this (coefficients normalised to max 1) vanishes.
FACTOR_TOL = 1e-8
#: Components whose normalised coefficients differ by less than this are the same.
SAME_TOL = 1e-7
#: A curve contains a component of degree d when it passes within ``CONTAIN_TOL`` (local
#: units) of each of up to ``CONTAIN_POINTS``, at least 3 d + 1, points of it spread
#: across the box: more than a cubic and the component share without a common component
#: (Bezout).  ``CONTAIN_LINES`` lines per direction across the box give those points
#: (the component's real roots on them).
#: The tolerance is that of merged components (``SAME_TOL`` on normalised coefficients
#: merged a curve 4e-8 away from a line, which an arrangement of candidates may not hold).
CONTAIN_TOL, CONTAIN_POINTS, CONTAIN_LINES = 1e-6, 12, 16
#: The curves checked are those below this (normalised coefficients, gradients below ~10
#: in the box) at two points of the component's traced arcs, which lie on it to rounding.
PROBE_TOL = 1e-5
#: Curves within this (local units) of a component carry it to rounding (the symmetric
#: robots' shared lines: ~1e-15); those farther, up to ``CONTAIN_TOL``, nearly coincide
#: with it (next to a flat face, families 1e-9 m apart), which depends on the height.
EXACT_TOL = 1e-11
#: A single orientation's plane whose curves factor into at most this many distinct
#: components is arranged with every curve by default (:func:`few_components`): a generic
#: m = 8 plane has 28 components, where pruning to candidates costs half the exhaustive
#: arrangement; at half as many or fewer (symmetric robots, shared attachments, flat
#: platforms) the exhaustive arrangement costs less.  (Next to a flat face, a generic
#: plane's families of nearly coincident curves count 16.)
FEW_COMPONENTS = 14
#: ... for planes of at most this many curves (m <= 9): with C(10, 6) = 210 curves and
#: more, the screen alone costs a tenth of a generic cross-section.
FEW_CURVES = 84


def curve_coefficients(robot, rotation: np.ndarray, frame: SliceFrame):
    """Coefficients of every f_S on the plane, in local coordinates.

    Substitutes the plane's height into the orientation's trivariate minors
    (:mod:`.minors`, flat-face factors divided out) and refits them in the slice's
    local frame (exact for cubics).

    Returns
    -------
    sets : list of tuple, length C(m, 6)
    C : ndarray, shape (C(m,6), 4, 4)
        Normalised coefficients (rows of zero curves left as zeros).
    zero : ndarray of bool
        f_S vanishes identically on the plane.
    residual : ndarray
        Relative fit residual (~1e-15 when the degree bound holds).
    sign : ndarray, shape (C(m,6),)
        sign(f_S) = sign * sign(C) off the curve (0 for zero curves).
    """
    mn = minors(robot, rotation)
    G, face_sign, zero = mn.plane(frame.z)
    nodes = poly.sample_nodes()
    p = frame.to_world3(nodes)  # (k, 3)
    X = (p - mn.centre) / mn.scale
    vals = mn.in_plane(G, X[:, 0], X[:, 1]).T  # (nS, k)
    _, hadamard = set_values(
        robot, rotation, p, mn.scale, mn.sets, mn.references, mn.reference_index, values=False
    )  # (nS, k)
    zero = zero | np.all(np.abs(vals) <= ZERO_CURVE_TOL * hadamard, axis=1)
    C, residual = poly.interpolate_tensor(vals.reshape(len(vals), 4, 4), 2)
    flat = C.reshape(len(C), -1)
    lead = np.where(
        zero, 1.0, flat[np.arange(len(C)), np.argmax(np.abs(flat), axis=1)]
    )  # each curve's largest coefficient
    out = np.where(zero[:, None, None], 0.0, C / lead[:, None, None])
    sign = np.where(zero, 0.0, np.sign(lead) * face_sign)
    residual = np.maximum(residual, mn.residual)
    return mn.sets, out, zero, residual, sign


def no_zero_in_box(C: np.ndarray, half_width: float = BOX_HALF_WIDTH) -> bool:
    """True when f cannot vanish on the square |u|, |v| <= half_width (a proof, not a test):
    the constant term outweighs every other term's largest possible magnitude."""
    i, j = np.nonzero(C)
    others = sum(abs(C[a, b]) * half_width ** (a + b) for a, b in zip(i, j) if a + b > 0)
    return abs(C[0, 0]) > (1 + 1e-9) * others


def _restrict(C: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """G[k, i, j]: coefficients of g_k(s, t) = f(s n_k + t d_k), n_k = d_k turned by +90°.

    ``directions`` (K, 2) unit vectors; one batched exact fit.
    """
    d = np.asarray(directions, float).reshape(-1, 2)
    n = np.column_stack([-d[:, 1], d[:, 0]])
    nodes = poly.sample_nodes(1.0)
    pts = nodes[None, :, :1] * n[:, None, :] + nodes[None, :, 1:] * d[:, None, :]  # (K, 16, 2)
    vals = poly.evaluate_rows(np.broadcast_to(C, (len(d), 4, 4)), pts[..., 0], pts[..., 1])
    G, _ = poly.interpolate_tensor(vals.reshape(len(d), 4, 4), 2, half_width=1.0)
    return G


def _line(n, s0) -> np.ndarray:
    """The line n . (u, v) = s0 as a (4, 4) polynomial, normalised."""
    L = np.zeros((4, 4))
    L[0, 0], L[1, 0], L[0, 1] = -s0, n[0], n[1]
    return poly.normalise(L)


def _line_residual(C: np.ndarray, phi: float, s0: float) -> np.ndarray:
    """f at four points of the line (cos phi, sin phi) . p = s0: all zero iff it is a component."""
    n = np.array([math.cos(phi), math.sin(phi)])
    d = np.array([-n[1], n[0]])
    t = np.array([-1.0, -1 / 3, 1 / 3, 1.0]) * 1.5
    pts = s0 * n + t[:, None] * d
    return poly.evaluate(C, pts[:, 0], pts[:, 1])


def _refine_line(
    C: np.ndarray, phi: float, s0: float, iters: int = 8
) -> tuple[float, float, float]:
    """Gauss–Newton on (phi, s0) so that the line lies on the curve; returns residual too
    (compiled: :func:`.kernels.refine_line`)."""
    if kernels.COMPILED:
        phi, s0, res = kernels.refine_line(
            np.ascontiguousarray(C, dtype=float), float(phi), float(s0), iters
        )
        return phi, s0, float(res)
    h = 1e-7
    for _ in range(iters):
        r = _line_residual(C, phi, s0)
        J = np.column_stack(
            [(_line_residual(C, phi + h, s0) - r) / h, (_line_residual(C, phi, s0 + h) - r) / h]
        )
        # least squares by the 2 x 2 normal equations in closed form (no LAPACK)
        a, b, d = np.sum(J[:, 0] * J[:, 0]), np.sum(J[:, 0] * J[:, 1]), np.sum(J[:, 1] * J[:, 1])
        g0, g1 = -np.sum(J[:, 0] * r), -np.sum(J[:, 1] * r)
        den = a * d - b * b
        step = (
            np.array([(d * g0 - b * g1) / den, (a * g1 - b * g0) / den])
            if den != 0
            else np.full(2, np.nan)
        )
        if not np.all(np.isfinite(step)) or np.abs(step).max() > 0.1:
            break
        phi, s0 = phi + step[0], s0 + step[1]
        if np.abs(step).max() < 1e-15:
            break
    return phi, s0, float(np.abs(_line_residual(C, phi, s0)).max())


def _line_factor(C: np.ndarray, d: int):
    """One real line dividing C (degree d >= 1), or None.

    Candidate directions are the real (or nearly real: parallel line pairs make double
    roots) asymptotic directions of the top-degree form; candidate offsets are the real
    roots of the restriction to the normal line through the origin, which every line
    component in that direction crosses.  Each candidate is refined in angle and
    offset and accepted when the curve vanishes on it to rounding.
    """
    top = np.array([C[d - j, j] for j in range(d + 1)])  # f_d(1, t) = sum top[j] t^j
    dirs = []
    if abs(top[d]) < 1e-6:
        dirs.append(np.array([0.0, 1.0]))
    nz = np.flatnonzero(np.abs(top) >= 1e-14)
    if nz.size and nz.max() >= 1:
        k = int(nz.max())
        for t in poly.roots_from_coefficients(top[None, : k + 1], k)[0]:
            if abs(t.imag) < 1e-4 * (1 + abs(t)):
                v = np.array([1.0, t.real])
                dirs.append(v / np.hypot(v[0], v[1]))
    if not dirs:
        return None
    Gs = _restrict(C, np.array(dirs))
    scale = np.abs(C).max()
    for dvec, G in zip(dirs, Gs):
        g0 = G[:, 0]  # g(s, 0): the normal line through the origin
        nz = np.flatnonzero(np.abs(g0) > 1e-13 * np.abs(G).max())
        if not nz.size or nz.max() == 0:
            continue
        k = int(nz.max())
        for s0 in poly.roots_from_coefficients(g0[None, : k + 1], k)[0]:
            if abs(s0.imag) > 1e-4 * (1 + abs(s0)):
                continue
            n = np.array([-dvec[1], dvec[0]])
            phi, s, res = _refine_line(C, math.atan2(n[1], n[0]), float(s0.real))
            if res < 1e-11 * scale:
                return _line(np.array([math.cos(phi), math.sin(phi)]), s)
    return None


def _divide(C: np.ndarray, L: np.ndarray) -> np.ndarray:
    """Quotient of C by the line L = l0 + lu u + lv v (exact division assumed).

    Synthetic division in the variable with the larger coefficient in L (v, or u by
    symmetry), whose other coefficients are polynomials in the remaining variable; the
    remainder (rounding) is dropped.  Elementwise arithmetic only.
    """
    swap = abs(L[1, 0]) > abs(L[0, 1])
    A, M = (C.T, L.T) if swap else (C, L)  # divide in v: A[i, j] u^i v^j by (a(u) + c v)
    c = M[0, 1]
    a = np.array([M[0, 0], M[1, 0], 0.0, 0.0])  # a(u) = l0 + lu u
    Q = np.zeros((4, 4))
    R = A.copy()  # running remainder, column j = coefficient polynomial of v^j
    for j in range(3, 0, -1):
        q = R[:, j] / c  # quotient term q(u) v^(j-1)
        Q[:, j - 1] = q
        R[:, j] = 0.0
        # subtract q(u) a(u) v^(j-1): (q * a) as a polynomial in u, degree <= 3
        qa = np.zeros(4)
        for k in range(4):
            if q[k]:
                qa[k:] += q[k] * a[: 4 - k]
        R[:, j - 1] -= qa
    return Q.T if swap else Q


def factor(C: np.ndarray) -> list[np.ndarray]:
    """Irreducible real factors (normalised, degree >= 1) of a polynomial of degree <= 3.

    Real lines are split off; what remains (degree 2 or 3 with no real line factor)
    is irreducible over the reals as a curve.  Constant factors are dropped.
    """
    out = []
    C = original = poly.normalise(C)
    while True:
        d = poly.degree(C, FACTOR_TOL)
        if d <= 0:
            return out
        if d == 1:
            out.append(_polish_line(original, poly.normalise(_clean(C))))
            return out
        L = _line_factor(C, d)
        if L is None:
            out.append(poly.normalise(_clean(C)))
            return out
        out.append(_polish_line(original, L))
        C = poly.normalise(_divide(C, L))


#: Factorisations already computed (a pure function of the coefficients): the rounds
#: of a candidate arrangement arrange the same kept curves again.
_FACTORS: dict = {}
_FACTORS_SIZE = 4096


def _factored(C: np.ndarray) -> tuple:
    key = C.tobytes()
    hit = _FACTORS.get(key)
    if hit is None:
        if len(_FACTORS) >= _FACTORS_SIZE:
            _FACTORS.clear()
        hit = _FACTORS[key] = tuple(factor(C))
    return hit


def _polish_line(C: np.ndarray, L: np.ndarray) -> np.ndarray:
    """The line L (a factor of a quotient of C) refined onto C itself: each division
    loses digits, and a line a little off its curve moves its intersection with a curve
    at a small angle by much more."""
    phi0, s00 = math.atan2(L[0, 1], L[1, 0]), float(-L[0, 0] / math.hypot(L[1, 0], L[0, 1]))
    phi, s0, res = _refine_line(C, phi0, s00)
    before = float(np.abs(_line_residual(C, phi0, s00)).max())
    return _line(np.array([math.cos(phi), math.sin(phi)]), s0) if res <= before else L


def _clean(C: np.ndarray) -> np.ndarray:
    C = C.copy()
    C[np.abs(C) < 1e-14 * np.abs(C).max()] = 0.0
    return C


def _canonical(C: np.ndarray) -> np.ndarray:
    return poly.normalise(C).ravel()


def _maybe_reducible(C: np.ndarray) -> np.ndarray:
    """Screen a stack of polynomials (N, 4, 4) for real line factors, vectorised.

    False means certainly no real line factor (the restriction to every line in every
    real asymptotic direction fails to vanish); True sends the curve to :func:`factor`.
    """
    deg = poly.degrees(C, FACTOR_TOL)
    flag = deg <= 1  # lines (and constants) are handled by factor() directly
    for d in (2, 3):
        sel = np.flatnonzero(deg == d)
        if not sel.size:
            continue
        top = np.stack([C[sel, d - j, j] for j in range(d + 1)], axis=1)  # f_d(1, t)
        vertical = np.abs(top[:, d]) < FACTOR_TOL
        flag[sel[vertical]] = True  # (0, 1) is an asymptotic direction: slow path
        rest = sel[~vertical]
        if not rest.size:
            continue
        t = poly.roots_from_coefficients(top[~vertical], d)  # (n, d)
        near_real = np.isfinite(t) & (np.abs(t.imag) < 1e-4 * (1 + np.abs(t)))
        gaps = np.abs(t[:, :, None] - t[:, None, :]) + np.eye(d)[None] * 1e9
        double = np.any(near_real & (gaps.min(axis=2) < 1e-4), axis=1)
        flag[rest[double]] = True  # parallel line pairs: decided by factor()
        real = np.isfinite(t) & (np.abs(t.imag) < 1e-7 * (1 + np.abs(t)))
        rows, cols = np.nonzero(real)
        if rows.size == 0:
            continue
        dirs = np.column_stack([np.ones(len(rows)), t[rows, cols].real])
        dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
        owner = rest[rows]
        n = np.column_stack([-dirs[:, 1], dirs[:, 0]])
        nodes = poly.sample_nodes(1.0)
        pts = nodes[None, :, :1] * n[:, None, :] + nodes[None, :, 1:] * dirs[:, None, :]
        G, _ = poly.interpolate_tensor(
            poly.evaluate_rows(C[owner], pts[..., 0], pts[..., 1]).reshape(len(owner), 4, 4),
            2,
            half_width=1.0,
        )  # (k, 4, 4)
        G = G / np.abs(G).reshape(len(G), -1).max(axis=1)[:, None, None]
        g = G[:, :2, d - 1]  # g_{d-1}(s) = g[0] + g[1] s
        linear = np.abs(g[:, 1]) >= FACTOR_TOL
        const = ~linear & (np.abs(g[:, 0]) >= FACTOR_TOL)
        flag[owner[~linear & ~const]] = True  # g_{d-1} vanishes: slow path
        s0 = np.where(linear, -g[:, 0] / np.where(linear, g[:, 1], 1), 0.0)
        vals = np.abs(np.einsum("kij,ki->kj", G, poly.powers(s0)))[:, :d].max(axis=1)
        flag[owner[linear & (vals < 1e-5)]] = True
    return flag


def components(
    sets: list, C: np.ndarray, zero: np.ndarray, orientation: int = 0, found: list | None = None
) -> list[Component]:
    """Distinct irreducible components of all non-zero curves, with their 6-sets.

    ``found`` (components of other orientations' curves on the same plane and frame)
    is extended in place: a component shared with one of them gains this orientation's
    6-sets, tagged with ``orientation``.
    """
    found = [] if found is None else found
    live = np.flatnonzero(~zero)
    slow = np.zeros(len(C), dtype=bool)
    if live.size:
        slow[live] = _maybe_reducible(C[live])
    keys = [_canonical(c.C) for c in found]
    for i in live:
        S = sets[i]
        for F in _factored(C[i]) if slow[i] else [C[i]]:
            if no_zero_in_box(F):
                continue  # e.g. a near-constant left by rounding: no point of it is traced
            key = _canonical(F)
            match = None
            if keys:
                diff = np.abs(np.array(keys) - key).max(axis=1)
                j = int(np.argmin(diff))
                if diff[j] < SAME_TOL:
                    match = j
            if match is None:
                keys.append(key)
                found.append(
                    Component(
                        C=poly.normalise(F),
                        degree=poly.degree(F, FACTOR_TOL),
                        sets=[S],
                        orientations=[orientation],
                    )
                )
            elif (orientation, S) not in zip(found[match].orientations, found[match].sets):
                found[match].sets.append(S)
                found[match].orientations.append(orientation)
    return found


def few_components(sets: list, C: np.ndarray, zero: np.ndarray) -> list | None:
    """The plane's components (:func:`components` of every curve) when they are at most
    ``FEW_COMPONENTS``: then arranging every one costs less than pruning the curves to
    candidates; else None.

    Symmetric robots, shared attachments and flat platforms make the C(m, 6) curves
    vanish, split into lines and coincide (the 28 curves of an 8-cable SeGeSTA plane
    are 8 components).  The candidate checks then meet pencils of coincident curves at
    every vertex, while the exhaustive arrangement of those few components is a handful
    of intersections.  The rule depends on the curves only (never on timing), in four
    parts: at most ``FEW_CURVES`` curves (m <= 9); some curve vanishes identically or
    two coincide (normalised coefficients equal to 1e-7: generic planes stop here, at
    the cost of a sort); at least half of them vanish
    identically or may have a real line factor (the vectorised screen that sends a curve
    to :func:`factor`: on generic designs few do, and nothing is factored); and the
    non-zero curves factor into at most ``FEW_COMPONENTS`` distinct components.  Those
    without a line factor are counted first (each is one component, none is factored).

    Parameters
    ----------
    sets, C, zero : a :func:`curve_coefficients` result's 6-sets, coefficients (n, 4, 4)
        and zero flags.

    Returns
    -------
    list of Component or None
    """
    live = np.flatnonzero(~zero)
    if len(C) > FEW_CURVES or (
        live.size == len(C)
        and len(np.unique(np.round(C.reshape(len(C), -1), 7), axis=0)) == len(C)
    ):
        return None  # many curves, or none vanishes and no two coincide: a generic plane
    flagged = _maybe_reducible(C[live]) if live.size else np.zeros(0, dtype=bool)
    if 2 * (np.count_nonzero(flagged) + len(C) - live.size) < len(C):
        return None
    if len(components(sets, C, zero | np.isin(np.arange(len(C)), live[flagged]))) > FEW_COMPONENTS:
        return None
    found = components(sets, C, zero)
    return found if len(found) <= FEW_COMPONENTS else None


def points_on(G: np.ndarray, box, lines: int = CONTAIN_LINES) -> np.ndarray:
    """Points (k, 2) of the curve G (4, 4) in the :class:`~.lines.Box` ``box``: its
    real roots on ``lines`` lines u = const and as many v = const across it
    (:func:`~.lines.line_roots`), but those a double root leaves off the curve."""
    lo, hi = box.corners.min(axis=0), box.corners.max(axis=0)
    out = []
    for k in (0, 1):
        at = np.linspace(lo[k], hi[k], lines + 2)[1:-1]
        line, _, w = line_roots(G[None], at, bool(k), box)
        out.append(np.column_stack([w, at[line]] if k else [at[line], w]))
    pts = np.concatenate(out)
    return pts[_distance(G[None], pts)[0] <= 1e-12]


def _distance(C: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """|f| / |grad f| (local units; 0 where f vanishes with its gradient) of each curve C
    (N, 4, 4) at each point (P, 2): (N, P)."""
    f = np.abs(poly.evaluate_grid(C, pts[:, 0], pts[:, 1]))
    g = np.hypot(
        poly.evaluate_grid(poly.d_du(C), pts[:, 0], pts[:, 1]),
        poly.evaluate_grid(poly.d_dv(C), pts[:, 0], pts[:, 1]),
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(f <= 1e-14, 0.0, f / g)


def containing(
    C: np.ndarray, comps: list, probes: np.ndarray, own: list, box
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per component, the curves C (N, 4, 4, normalised) that contain it, and how far
    (local units) they pass from it: (indices into C, distances).  Its ``own`` curves
    (indices) and the others that vanish at its two ``probes`` (K, 2, 2: points known on
    it, e.g. of its traced arcs) are candidates; an own curve's distance is the larger
    at the probes, another's at its points in ``box`` (:func:`points_on`, up to
    ``CONTAIN_POINTS`` of them spread along it), and it is kept within ``CONTAIN_TOL``
    (with fewer than 3 d + 1 points in the box, nothing is proven: none is kept).
    Which 6-sets carry an arc is then a property of the plane, not of which curves an
    arrangement held."""
    P = probes.reshape(-1, 2)
    f = np.abs(poly.evaluate_grid(C, P[:, 0], P[:, 1])).reshape(len(C), len(comps), 2)
    near = f.max(axis=2) <= PROBE_TOL
    out = []
    for k, G in enumerate(comps):
        mine = np.asarray(own[k], dtype=int)
        near[mine, k] = False
        rows = np.flatnonzero(near[:, k])
        if len(mine) + len(rows) <= 1:  # its own curve alone (most components): at distance 0
            out.append((mine, np.zeros(len(mine))))
            continue
        at_probes = _distance(C[mine], probes[k]).max(axis=1)
        pts = points_on(G.C, box) if len(rows) else np.zeros((0, 2))
        if len(pts) < 3 * max(G.degree, 1) + 1:
            out.append((mine, at_probes))
            continue
        pts = pts[poly.spread(len(pts), CONTAIN_POINTS)]
        dist = _distance(C[rows], pts).max(axis=1)
        keep = dist <= CONTAIN_TOL
        out.append((np.concatenate([mine, rows[keep]]), np.concatenate([at_probes, dist[keep]])))
    return out
